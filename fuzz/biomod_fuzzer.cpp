// libFuzzer target: salto::io::ParseBiomod on arbitrary bytes (docs/robustness.md).
//
// The contract under test: any text either reads as a body whose segments BodyModel::Build
// accepts, or is rejected with exactly one salto::io::DiveFileError whose message is one line.
// Any other exception, a crash, a sanitizer report, a hang or a leak is a bug. A body that
// reads must survive the writer's round trip: BiomodText read back gives a body with as many
// segments and coordinates and the same whole-body mass, centre of mass and inertia.
#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "salto/io/biomod.hpp"
#include "salto/mass_properties.hpp"

namespace {

// The writer only permutes, negates and re-frames by rotations of unit axes; what it changes is
// rounding, ~1e-15 relative. This leaves room for the composition of a deep random tree.
constexpr double kRoundTripTolerance = 1e-9;

[[noreturn]] void Bug(const char* what, const std::string& detail) {
  std::fprintf(stderr, "biomod_fuzzer: %s\n%s\n", what, detail.c_str());
  std::abort();
}

void CheckMessage(const salto::io::DiveFileError& e) {
  const std::string message = e.what();
  if (message.find('\n') != std::string::npos || message.find('\r') != std::string::npos)
    Bug("a message of more than one line", message);
  if (e.line() < 0) Bug("a negative line number", message);
  if (e.key().empty()) Bug("a message without a key", message);
}

salto::MassProperties AtZero(const salto::BodyModel& model) {
  salto::Workspace ws(model);
  ws.q.setZero();
  ws.qdot.setZero();
  return salto::ComputeMassProperties(model, ws.q.data(), ws.qdot.data(), &ws);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // the second axis convention of the shared models, chosen by the input's length
  salto::io::BiomodOptions options;
  if (size % 2 == 1) options = {"y", "-x"};
  salto::io::BiomodBody body;
  try {
    body = salto::io::ParseBiomod(text, "fuzz.bioMod", options);
  } catch (const salto::io::DiveFileError& e) {
    CheckMessage(e);
    return 0;
  }
  std::string written;
  try {
    const salto::BodyModel model = salto::BodyModel::Build(body.segments);
    written = salto::io::BiomodText(model, "fuzz", options);
    const salto::BodyModel again = salto::BodyModel::Build(
        salto::io::ParseBiomod(written, "written.bioMod", options).segments);
    if (again.num_segments() != model.num_segments() ||
        again.num_coordinates() != model.num_coordinates())
      Bug("the written model has another tree", written);
    const salto::MassProperties a = AtZero(model), b = AtZero(again);
    const double length = std::sqrt(a.I_Cm_B.trace() / a.mass) + a.p_BoCm_B.norm();
    if (!(std::abs(a.mass - b.mass) <= kRoundTripTolerance * a.mass) ||
        !((a.p_BoCm_B - b.p_BoCm_B).norm() <= kRoundTripTolerance * length) ||
        !((a.I_Cm_B - b.I_Cm_B).norm() <= kRoundTripTolerance * a.I_Cm_B.norm()))
      Bug("the written model has other mass properties", written);
  } catch (const salto::ModelError& e) {
    Bug("segments that read do not build", e.what());
  } catch (const salto::io::DiveFileError& e) {
    Bug("the written model of a body is rejected", e.what() + std::string("\n") + written);
  }
  return 0;
}
