#include "salto/io/yeadon_file.hpp"

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

#include "detail/edit_distance.hpp"
#include "detail/yaml_event_budget.hpp"

namespace salto::io {
namespace {

// A measurement file is a few kilobytes; anything much larger is no such file (or a device).
constexpr size_t kMaxFileBytes = size_t{4} << 20;
constexpr size_t kMaxShown = 60;      // bytes of a found value a message shows
constexpr size_t kMaxSuggested = 64;  // keys longer than this get no did-you-mean hint
constexpr const char* kFactor = "measurementconversionfactor";
constexpr const char* kTotalMass = "totalmass";

// 1-based line of a mark; yaml-cpp marks some nodes with no position (-1): those go to line 1.
int LineOf(const YAML::Mark& mark) { return std::max(mark.line + 1, 1); }

std::string Lower(std::string_view s) {
  std::string out(s);
  for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// "; did you mean 'X'?" for the candidate closest to `key` (case aside), or "".
template <typename Names>
std::string Suggestion(const std::string& key, const Names& candidates) {
  if (key.size() > kMaxSuggested) return "";
  std::string best;
  size_t best_d = 3;  // suggest only close matches
  for (std::string_view candidate : candidates) {
    const size_t d = Lower(key) == Lower(candidate) ? 0 : detail::EditDistance(key, candidate);
    if (d < best_d) best_d = d, best = std::string(candidate);
  }
  return best.empty() ? "" : "; did you mean '" + best + "'?";
}

// A found value as a message shows it: quoted and cut.
std::string Shown(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  const std::string& s = n.Scalar();
  return "'" + (s.size() > kMaxShown ? s.substr(0, kMaxShown) + "..." : s) + "'";
}

// One `key: value` entry of the file's mapping, with the line of its key.
struct Entry {
  std::string key;
  YAML::Node value;
  int line = 1;
};

// The entries of a file that is one YAML mapping of distinct names to values, in file order.
// `what` describes the file's content for messages ("measurement names to values").
std::vector<Entry> ReadMapping(const std::string& text, const std::string& file,
                               const std::string& what) {
  if (text.size() > kMaxFileBytes)
    throw DiveFileError(file, 0, "(file)",
                        fmt::format("larger than {} MiB; a Yeadon file is a few kilobytes of text",
                                    kMaxFileBytes >> 20));
  std::vector<YAML::Node> documents;
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    detail::EventBudget budget(text.size());
    while (parser.HandleNextDocument(budget)) {
    }
    documents = YAML::LoadAll(text);
  } catch (const detail::EventBudget::Exceeded& e) {
    throw DiveFileError(file, LineOf(e.mark), "(syntax)",
                        "the YAML parser does not advance here (a ',' outside [...] or {...}?)");
  } catch (const YAML::DeepRecursion& e) {
    throw DiveFileError(file, LineOf(e.mark), "(syntax)",
                        "the YAML nests too deeply; a Yeadon file is flat `name: value` lines");
  } catch (const YAML::Exception& e) {
    throw DiveFileError(file, LineOf(e.mark), "(syntax)", e.msg);
  }
  if (documents.size() > 1) {
    const YAML::Mark mark = documents[1].Mark();
    const int line = mark.line >= 0 ? mark.line + 1
                                    : static_cast<int>(std::count(text.begin(), text.end(), '\n'));
    throw DiveFileError(file, std::max(line, 1), "(file)",
                        "a second YAML document; a Yeadon file holds exactly one");
  }
  const YAML::Node root = documents.empty() ? YAML::Node() : documents.front();
  if (!root.IsMap())
    throw DiveFileError(file, root.IsDefined() ? LineOf(root.Mark()) : 1, "(file)",
                        "found " + Shown(root) + "; expected a mapping of " + what);
  std::vector<Entry> entries;
  std::map<std::string, int> first_line;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const int line = LineOf(it->first.Mark());
    if (!it->first.IsScalar())
      throw DiveFileError(file, line, "(file)",
                          "found " + Shown(it->first) + " as a key; expected a name");
    const std::string key = it->first.Scalar();
    if (key.empty()) throw DiveFileError(file, line, "(file)", "an empty key; expected a name");
    // yaml-cpp keeps repeated keys; a repeated measurement is an error, not an override
    if (const auto [at, fresh] = first_line.emplace(key, line); !fresh)
      throw DiveFileError(
          file, line, key,
          "appears twice (first on line " + std::to_string(at->second) + "); give each name once");
    entries.push_back({key, it->second, line});
  }
  return entries;
}

// The entry's value as a finite number.
double Number(const Entry& e, const std::string& file, const std::string& expected) {
  if (!e.value.IsDefined() || e.value.IsNull())
    throw DiveFileError(file, e.line, e.key, "has no value; expected " + expected);
  double x = 0;
  if (!e.value.IsScalar() || !YAML::convert<double>::decode(e.value, x))
    throw DiveFileError(file, e.line, e.key, "found " + Shown(e.value) + "; expected " + expected);
  if (!std::isfinite(x))
    throw DiveFileError(file, e.line, e.key,
                        "found " + Shown(e.value) + "; expected a finite number");
  return x;
}

bool IsMeasurement(const std::string& key) {
  const auto& names = yeadon::MeasurementNames();
  return std::find(names.begin(), names.end(), key) != names.end();
}

// The measurements and the line of each key.
struct ParsedMeasurements {
  yeadon::Measurements measurements;
  std::map<std::string, int> lines;
};

ParsedMeasurements Parse(const std::string& text, const std::string& file) {
  const std::vector<Entry> entries =
      ReadMapping(text, file, "measurement names to values (`Ls1L: 4.9`)");
  ParsedMeasurements out;
  std::optional<double> factor;
  std::map<std::string, double> raw;
  for (const Entry& e : entries) {
    out.lines[e.key] = e.line;
    if (e.key == kFactor) {
      factor = Number(e, file, "the factor that turns the values into metres (0.01 for cm)");
      if (*factor == 0)
        throw DiveFileError(file, e.line, e.key,
                            "0; give the factor that turns the values into metres (0.01 for "
                            "centimetres, 1 for metres)");
      if (*factor < 0)
        throw DiveFileError(file, e.line, e.key,
                            "negative; give the factor that turns the values into metres (0.01 "
                            "for centimetres, 1 for metres)");
    } else if (e.key == kTotalMass) {
      const double m = Number(e, file, "the measured mass in kg (a value <= 0 means none)");
      if (m > 0) out.measurements.total_mass_kg = m;
    } else if (IsMeasurement(e.key)) {
      const double x = Number(e, file, "a number (a length, perimeter, width or depth)");
      if (x < 0)
        throw DiveFileError(
            file, e.line, e.key,
            "negative (" + Shown(e.value) + "); a length, perimeter, width or depth is >= 0");
      raw[e.key] = x;
    } else {
      std::vector<std::string_view> known(yeadon::MeasurementNames().begin(),
                                          yeadon::MeasurementNames().end());
      known.push_back(kFactor);
      known.push_back(kTotalMass);
      throw DiveFileError(file, e.line, e.key,
                          "not a name of Yeadon's measurement file" + Suggestion(e.key, known) +
                              " (names: the 95 measurements Ls1L..Lk6d, " + kFactor + ", " +
                              kTotalMass + ")");
    }
  }
  if (!factor)
    throw DiveFileError(file, 1, kFactor,
                        "missing; give the factor that turns the values into metres (0.01 for "
                        "centimetres, 1 for metres)");
  for (std::string_view name : yeadon::MeasurementNames())
    if (!raw.count(std::string(name)))
      throw DiveFileError(file, 1, std::string(name),
                          "missing; a Yeadon measurement file gives all 95 measurements");
  for (const auto& [key, x] : raw) {
    const double metres = x * *factor;
    if (!std::isfinite(metres))
      throw DiveFileError(file, out.lines.at(key), key,
                          "times measurementconversionfactor is not a finite number");
    out.measurements.values_m[key] = metres;
  }
  return out;
}

// The whole stream, or a DiveFileError beyond kMaxFileBytes.
std::string ReadBounded(std::istream& in, const std::string& file) {
  std::string text;
  std::vector<char> chunk(size_t{1} << 16);
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    text.append(chunk.data(), static_cast<size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes)
      throw DiveFileError(file, 0, "(file)",
                          fmt::format("larger than {} MiB; a Yeadon file is a few kilobytes of "
                                      "text",
                                      kMaxFileBytes >> 20));
  }
  if (in.bad()) throw DiveFileError(file, 0, "(file)", "cannot read this file");
  return text;
}

}  // namespace

yeadon::Measurements ParseYeadonMeasurements(const std::string& text, const std::string& name) {
  return Parse(text, name).measurements;
}

yeadon::Body ParseYeadonBody(const std::string& text, const std::string& name,
                             const yeadon::Options& options) {
  const ParsedMeasurements parsed = Parse(text, name);
  try {
    return yeadon::Build(parsed.measurements, options);
  } catch (const yeadon::MeasurementError& e) {
    const auto it = parsed.lines.find(e.measurement());
    throw DiveFileError(name, it != parsed.lines.end() ? it->second : 1, e.measurement(),
                        e.problem());
  }
}

yeadon::Body LoadYeadonBody(const std::string& path, const yeadon::Options& options) {
  if (path == "-") return ParseYeadonBody(ReadBounded(std::cin, "<stdin>"), "<stdin>", options);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw DiveFileError(path, 0, "(file)", "cannot read this file: it is a folder");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DiveFileError(path, 0, "(file)", "cannot read this file");
  return ParseYeadonBody(ReadBounded(in, path), path, options);
}

std::map<std::string, double> ParseYeadonConfiguration(const std::string& text,
                                                       const std::string& name) {
  const std::vector<Entry> entries =
      ReadMapping(text, name, "Yeadon's configuration variables to angles in radians");
  const auto& names = yeadon::ConfigurationNames();
  std::map<std::string, double> out;
  for (const Entry& e : entries) {
    if (std::find(names.begin(), names.end(), e.key) == names.end())
      throw DiveFileError(name, e.line, e.key,
                          "not one of Yeadon's 21 configuration variables" +
                              Suggestion(e.key, names) + " (somersault, tilt, twist, ...)");
    out[e.key] = Number(e, name, "an angle in radians");
  }
  for (std::string_view variable : names)
    if (!out.count(std::string(variable)))
      throw DiveFileError(name, 1, std::string(variable),
                          "missing; a configuration gives all 21 variables (radians)");
  return out;
}

}  // namespace salto::io
