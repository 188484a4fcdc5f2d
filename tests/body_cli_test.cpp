// End-to-end tests of salto body and salto export, and of dive files whose body is a Yeadon
// measurement file or a .bioMod model: real processes, real files.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "salto/body_summary.hpp"
#include "salto/io/dive_file.hpp"
#include "support/run_command.hpp"

namespace salto {
namespace {

using nlohmann::json;
using testing::ReadFile;
using testing::RunCommand;
using testing::SaltoBinary;

const std::string kSource = SALTO_SOURCE_DIR;
const std::string kYeadon = kSource + "/../shared/data/yeadon/";
const std::string kBiomod = kSource + "/../shared/data/biomod/";

// Numbers printed in shortest round-trip form and read back: exact; two routes to one body
// (a file on its own, the same file named by a dive file) build the same segments bit for bit.
constexpr double kExact = 0;
// An exported .bioMod read back: the same body up to the rounding of re-expressed frames.
constexpr double kRoundTrip = 1e-12;  // relative

std::string Salto(const std::string& args) { return SaltoBinary() + " " + args; }

std::filesystem::path TempDir() { return testing::FreshTempDir("salto_body_cli"); }

std::string Write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

json BodyJson(const std::string& file, const std::string& more = "") {
  const auto r = RunCommand(Salto("body " + file + " --json" + more));
  EXPECT_EQ(r.status, 0) << r.err;
  return r.status == 0 ? json::parse(r.out) : json();
}

double Rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

void ExpectSameBody(const json& a, const json& b, double tolerance) {
  ASSERT_FALSE(a.is_null());
  ASSERT_FALSE(b.is_null());
  EXPECT_LE(Rel(a["mass"], b["mass"]), tolerance);
  for (int k = 0; k < 3; ++k)
    EXPECT_LE(Rel(a["principal_moments"][k], b["principal_moments"][k]), tolerance) << k;
}

std::string YeadonDive(const std::string& measurements, const std::string& motion = "{}") {
  return "name: yeadon test\nbody: {yeadon: " + measurements + "}\nmotion: " + motion +
         "\ntakeoff: {angular_momentum: [0, 60, 0]}\nduration: 1.0\n";
}

TEST(BodyCli, PrintsTheDocumentedKeysForADiveFile) {
  const json doc = BodyJson(kSource + "/examples/default.yaml");
  for (const char* key :
       {"mass", "com", "inertia", "principal_moments", "principal_axes", "segments"})
    EXPECT_TRUE(doc.contains(key)) << key;
  EXPECT_EQ(doc["schema"], "salto.body/1");
  // the library's own summary of the same dive
  const Dive dive = io::LoadDiveFile(kSource + "/examples/default.yaml");
  Eigen::VectorXd q(dive.body.num_coordinates()), qdot(q.size());
  dive.motion.Evaluate(0, q.data(), qdot.data());
  const BodySummary s = SummariseBody(dive.body, q);
  EXPECT_EQ(doc["mass"].get<double>(), s.mass);
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(doc["principal_moments"][k].get<double>(), s.principal.moments[k]);
  EXPECT_EQ(doc["segments"].size(), static_cast<size_t>(dive.body.num_segments()));
  EXPECT_TRUE(doc["segments"][0]["parent"].is_null());
  // the table names every segment
  const auto r = RunCommand(Salto("body " + kSource + "/examples/default.yaml"));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& g : doc["segments"])
    EXPECT_NE(r.out.find(g["name"].get<std::string>()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("principal moments"), std::string::npos) << r.out;
}

TEST(BodyCli, AtATimeTakesTheShapeOfTheDive) {
  // the default dive's arm moves from overhead to the side in its first stage
  const std::string file = kSource + "/examples/default.yaml";
  const json start = BodyJson(file), later = BodyJson(file, " --at 0.3");
  EXPECT_EQ(later["time"], 0.3);
  EXPECT_NE(start["principal_moments"][0], later["principal_moments"][0]);
  EXPECT_EQ(start["mass"], later["mass"]);
  EXPECT_EQ(RunCommand(Salto("body " + file + " --at 100")).status, 2);
}

TEST(BodyCli, AYeadonFileAloneAndInADiveAreTheSameBody) {
  const auto dir = TempDir();
  const json alone = BodyJson(kYeadon + "male1.txt");
  const json in_dive = BodyJson(Write(dir / "d.yaml", YeadonDive(kYeadon + "male1.txt")));
  ExpectSameBody(alone, in_dive, kExact);
  EXPECT_EQ(alone["segments"].size(), 11u);
  EXPECT_EQ(alone["segments"][0]["name"], "P");
  EXPECT_TRUE(alone["coordinates"].contains("CA1extension"));
  // a posture in Yeadon's names: both arms raised overhead sideways changes the moments
  const json arms_up =
      BodyJson(Write(dir / "up.yaml", YeadonDive(kYeadon + "male1.txt",
                                                 "{CA1adduction: {start_deg: -180}, CB1abduction: "
                                                 "{start_deg: 180}}")));
  EXPECT_GT(arms_up["principal_moments"][2].get<double>(),
            alone["principal_moments"][2].get<double>());
  EXPECT_EQ(arms_up["mass"], alone["mass"]);
  std::filesystem::remove_all(dir);
}

TEST(BodyCli, StadiaThatCannotBeFormedAreNotedNeverSilent) {
  const auto r = RunCommand(Salto("body " + kYeadon + "female1.txt --json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const json doc = json::parse(r.out);
  ASSERT_FALSE(doc["notes"].empty());
  const auto table = RunCommand(Salto("body " + kYeadon + "female1.txt"));
  EXPECT_NE(table.err.find("salto: note:"), std::string::npos) << table.err;
}

TEST(BodyCli, EveryShippedBiomodLoads) {
  for (const auto& entry : std::filesystem::directory_iterator(kBiomod)) {
    if (entry.path().extension() != ".bioMod") continue;
    const json doc = BodyJson(entry.path().string());
    ASSERT_FALSE(doc.is_null()) << entry.path();
    EXPECT_GT(doc["mass"].get<double>(), 30) << entry.path();
    EXPECT_GT(doc["principal_moments"][0].get<double>(), 0) << entry.path();
  }
}

TEST(BodyCli, ExportWritesABiomodThatReadsBackToTheSameBody) {
  const auto dir = TempDir();
  for (const std::string& file :
       {kSource + "/examples/designed_human_1.5_somersaults_3_twists.yaml",
        kSource + "/examples/default.yaml", kYeadon + "male2.txt",
        kBiomod + "BioptimPaperExamples_JeChMesh_8DoF.bioMod"}) {
    const std::string out = (dir / "body.bioMod").string();
    const auto r = RunCommand(Salto("export " + file + " --biomod " + out));
    ASSERT_EQ(r.status, 0) << file << ": " << r.err;
    // the model is the body in its zero shape (a dive's take-off shape is its motion's)
    const Dive dive = io::LoadBodyFile(file);
    const BodySummary s =
        SummariseBody(dive.body, Eigen::VectorXd::Zero(dive.body.num_coordinates()));
    const json exported = BodyJson(out);
    ASSERT_FALSE(exported.is_null()) << file;
    EXPECT_EQ(exported["segments"].size(), s.segments.size()) << file;
    EXPECT_EQ(exported["coordinates"].size(), static_cast<size_t>(dive.body.num_coordinates()));
    EXPECT_LE(Rel(exported["mass"], s.mass), kRoundTrip) << file;
    for (int k = 0; k < 3; ++k)
      EXPECT_LE(Rel(exported["principal_moments"][k], s.principal.moments[k]), kRoundTrip)
          << file << " " << k;
  }
  std::filesystem::remove_all(dir);
}

TEST(BodyCli, FaultsInTheNamedFilesAreLocatedThere) {
  const auto dir = TempDir();
  // a measurement file with a negative value: the message names that file, line and key
  std::string text = ReadFile(kYeadon + "male1.txt");
  const size_t at = text.find("Ls1L:");
  ASSERT_NE(at, std::string::npos);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  text.replace(at, text.find('\n', at) - at, "Ls1L: -15.2");
  const std::string bad = Write(dir / "bad_male.txt", text);
  auto r = RunCommand(Salto("body " + Write(dir / "d.yaml", YeadonDive(bad)) + " --json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad_male.txt:" + std::to_string(line) + ": Ls1L"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "");
  // a missing measurement file: named, from the dive file's folder
  r = RunCommand(Salto("simulate " + Write(dir / "m.yaml", YeadonDive("nobody.txt"))));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("nobody.txt"), std::string::npos) << r.err;
  // a .bioMod with an unknown keyword
  const std::string model = Write(dir / "bad.bioMod",
                                  "version 4\nsegment Trunk\n  rotations xyz\n  translations xyz\n"
                                  "  mass 50\n  inertia_xxyyzz 1 1 0.5\n  colour 1\nendsegment\n");
  r = RunCommand(Salto("body " + model));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad.bioMod:7:"), std::string::npos) << r.err;
  // two sources for one body
  r = RunCommand(Salto("body " + Write(dir / "two.yaml",
                                       "body: {preset: human, yeadon: x.txt}\ntakeoff: "
                                       "{angular_momentum: [0, 1, 0]}\nduration: 1\n")));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("not both"), std::string::npos) << r.err;
  // an unknown density set
  r = RunCommand(
      Salto("body " + Write(dir / "dens.yaml",
                            "body: {yeadon: " + kYeadon +
                                "male1.txt, density: lead}\ntakeoff: {angular_momentum: [0, "
                                "1, 0]}\nduration: 1\n")));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("dempster"), std::string::npos) << r.err;
  EXPECT_EQ(RunCommand(Salto("body " + (dir / "none.bioMod").string())).status, 2);
  std::filesystem::remove_all(dir);
}

TEST(BodyCli, DensitiesAndMassScaleTheYeadonBody) {
  const auto dir = TempDir();
  auto dive = [&](const std::string& options) {
    return Write(dir / "d.yaml", "body: {yeadon: " + kYeadon + "male1.txt" + options +
                                     "}\ntakeoff: {angular_momentum: [0, 1, 0]}\nduration: 1\n");
  };
  const json dempster = BodyJson(dive(""));
  const json chandler = BodyJson(dive(", density: chandler"));
  EXPECT_NE(dempster["mass"], chandler["mass"]);
  const json scaled = BodyJson(dive(", mass_kg: 70"));
  EXPECT_NEAR(scaled["mass"].get<double>(), 70, 1e-9);
  // scaling every density by one factor scales every moment by it
  const double f = 70 / dempster["mass"].get<double>();
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(scaled["principal_moments"][k].get<double>(),
                f * dempster["principal_moments"][k].get<double>(),
                1e-12 * scaled["principal_moments"][k].get<double>());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace salto
