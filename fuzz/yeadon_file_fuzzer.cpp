// libFuzzer target: Yeadon measurement files, salto::io::ParseYeadonMeasurements then
// salto::yeadon::Build, and configuration files, salto::io::ParseYeadonConfiguration, on arbitrary
// bytes (docs/robustness.md).
//
// The contract under test: any text either parses or is rejected with exactly one
// salto::io::DiveFileError whose message is one line; measurements that parse either build a
// body, with the sides averaged and apart, or are rejected with exactly one
// salto::yeadon::MeasurementError naming a measurement, in one line. A body that builds has 11
// segments of 40 solids with finite, positive masses and is a valid BodyModel. Any other
// exception, a crash, a sanitizer report, a hang or a leak is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "salto/body.hpp"
#include "salto/io/yeadon_file.hpp"
#include "salto/yeadon/body.hpp"

namespace {

[[noreturn]] void Bug(const char* what, const std::string& detail) {
  std::fprintf(stderr, "yeadon_file_fuzzer: %s\n%s\n", what, detail.c_str());
  std::abort();
}

bool OneLine(const std::string& s) {
  return s.find('\n') == std::string::npos && s.find('\r') == std::string::npos;
}

void CheckMessage(const salto::io::DiveFileError& e) {
  const std::string message = e.what();
  if (!OneLine(message)) Bug("a file message of more than one line", message);
  if (e.line() < 0) Bug("a negative line number", message);
  if (e.key().empty()) Bug("a message without a key", message);
}

void CheckBody(const salto::yeadon::Body& body, const std::string& text) {
  if (body.segments.size() != 11 || body.solids.size() != 40)
    Bug("a body without its 11 segments and 40 solids", text);
  for (const salto::SegmentSpec& s : body.segments)
    if (!std::isfinite(s.mass) || !(s.mass > 0) || !s.I_Scm_S.allFinite() ||
        !s.p_SoScm_S.allFinite() || !s.p_PoSo_P.allFinite())
      Bug("a segment with a mass or inertia that is not finite and positive", s.name + "\n" + text);
  for (const std::string& w : body.warnings)
    if (!OneLine(w)) Bug("a warning of more than one line", w);
  try {
    salto::BodyModel::Build(body.segments);
  } catch (const salto::ModelError& e) {
    Bug("a built body that is no valid model", e.what() + std::string("\n") + text);
  }
}

void Build(const salto::yeadon::Measurements& m, bool symmetric, const std::string& text) {
  salto::yeadon::Options options;
  options.symmetric = symmetric;
  try {
    CheckBody(salto::yeadon::Build(m, options), text);
  } catch (const salto::yeadon::MeasurementError& e) {
    const std::string message = e.what();
    if (!OneLine(message)) Bug("a measurement message of more than one line", message);
    if (e.measurement().empty()) Bug("a measurement error naming no measurement", message);
    if (message != e.measurement() + ": " + e.problem())
      Bug("a measurement message not NAME: problem", message);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const salto::yeadon::Measurements m = salto::io::ParseYeadonMeasurements(text, "fuzz.txt");
    if (m.values_m.size() != 95) Bug("parsed measurements that are not the 95", text);
    Build(m, true, text);
    Build(m, false, text);
  } catch (const salto::io::DiveFileError& e) {
    CheckMessage(e);
  }
  try {
    const auto q = salto::io::ParseYeadonConfiguration(text, "fuzz.cfg");
    if (q.size() != 21) Bug("a configuration without its 21 variables", text);
    for (const auto& [name, angle] : q)
      if (!std::isfinite(angle)) Bug("a configuration angle that is not finite", name);
  } catch (const salto::io::DiveFileError& e) {
    CheckMessage(e);
  }
  return 0;
}
