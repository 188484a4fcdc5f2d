// End-to-end tests of `salto optimise`: real processes, real files; the written dive is
// simulated by `salto simulate` and must make what the JSON claims.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>

#include "salto/io/dive_file.hpp"
#include "support/run_command.hpp"

namespace salto {
namespace {

using testing::ReadFile;
using testing::RunCommand;
using testing::SaltoBinary;

// The designer's landing contract, 1e-6 rad, in turns and degrees (what simulate --json gives).
constexpr double kLandingTurns = 1e-6 / (2 * std::numbers::pi);
constexpr double kLandingDeg = 1e-6 * 180 / std::numbers::pi;

std::string Salto(const std::string& args) { return SaltoBinary() + " " + args; }

nlohmann::json SimulateJson(const std::string& file, const std::filesystem::path& dir) {
  const std::string json = (dir / "result.json").string();
  const auto r = RunCommand(Salto("simulate -q " + file + " --json " + json));
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(ReadFile(json));
}

TEST(OptimiseCli, TheHumansMostTwistsLandAsTheJsonClaims) {
  const auto dir = testing::FreshTempDir("salto_optimise_cli");
  const std::string out = (dir / "best.yaml").string(), history = (dir / "history.csv").string();
  const auto r = RunCommand(
      Salto("optimise --body human --somersaults 1.5 --flight-time 1.85 --maximise twists --free "
            "right_shoulder_abduction left_shoulder_abduction left_hip_abduction --json --out " +
            out + " --history " + history));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"twists", "somersaults", "objective", "evaluations", "seconds", "parameters", "file"})
    EXPECT_TRUE(j.contains(key)) << key;
  const int n = j["twists"].get<int>();
  EXPECT_GE(n, 4);
  EXPECT_EQ(j["somersaults"].get<double>(), 1.5);
  EXPECT_EQ(j["file"].get<std::string>(), out);
  EXPECT_EQ(j["parameters"].size(), 5u);
  EXPECT_LE(j["objective"].get<double>(), 1.85);  // the minimum flight of the n twists
  const nlohmann::json s = SimulateJson(out, dir);
  EXPECT_NEAR(s["final"]["somersaults"].get<double>(), 1.5, kLandingTurns);
  EXPECT_NEAR(std::abs(s["final"]["twists"].get<double>()), n, kLandingTurns);
  EXPECT_NEAR(s["final"]["tilt_deg"].get<double>(), 0, kLandingDeg);
  const std::string csv = ReadFile(history);
  EXPECT_EQ(csv.rfind("evaluation,stage,twists,local,run,feasible,objective,best\n", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), j["evaluations"].get<int>() + 1);
  std::filesystem::remove_all(dir);
}

TEST(OptimiseCli, MinimisingAtFixedTwistsPrintsTheOptimum) {
  const auto dir = testing::FreshTempDir("salto_optimise_cli_min");
  const std::string out = (dir / "least.yaml").string();
  const std::string command =
      "optimise --body one_arm_diver --code 5134D --flight-time 1.7 --minimise effort "
      "--free right_arm_abduction --out ";
  const auto r = RunCommand(Salto(command + out + " --threads 1"));
  ASSERT_EQ(r.status, 0) << r.err;
  // another thread count writes the same file, byte for byte
  const std::string out2 = (dir / "least2.yaml").string();
  ASSERT_EQ(RunCommand(Salto(command + out2 + " --threads 3 -q")).status, 0);
  EXPECT_EQ(ReadFile(out), ReadFile(out2));
  EXPECT_NE(r.out.find("optimised dive: 1.5 somersaults, 2 twists"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("right_arm_abduction.to"), std::string::npos) << r.out;
  const nlohmann::json s = SimulateJson(out, dir);
  EXPECT_NEAR(std::abs(s["final"]["twists"].get<double>()), 2, kLandingTurns);
  std::filesystem::remove_all(dir);
}

// The command of issue #17 that ended in "the design did not converge" (exit 1): Yeadon's male1
// with both arms in 3D. It must end in a dive that lands, designed at the flight time.
TEST(OptimiseCli, YeadonMale1WithBothArmsIn3DEndsInALandingDive) {
  const auto dir = testing::FreshTempDir("salto_optimise_cli_male1");
  const std::string out = (dir / "male1.yaml").string();
  const auto r = RunCommand(Salto(
      "optimise --body " + std::string(SALTO_SOURCE_DIR) +
      "/examples/yeadon_male1_1.5_somersaults_2_twists.yaml --somersaults 1.5 --flight-time 1.85 "
      "--maximise twists --free CB1abduction CA1adduction CB1extension CA1extension --bounds "
      "CB1abduction=0:180 CA1adduction=-180:20 CB1extension=-180:40 CA1extension=-180:40 "
      "--threads 0 --json --out " +
      out));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const int n = j["twists"].get<int>();
  EXPECT_GE(n, 3);  // docs/optimise.md: 3 with the arms in the frontal plane
  ASSERT_FALSE(j["twists_tried"].empty());
  EXPECT_TRUE(j["twists_tried"].back()["designed"].get<bool>());
  const nlohmann::json s = SimulateJson(out, dir);
  EXPECT_NEAR(s["final"]["somersaults"].get<double>(), 1.5, kLandingTurns);
  EXPECT_NEAR(std::abs(s["final"]["twists"].get<double>()), n, kLandingTurns);
  EXPECT_NEAR(s["final"]["tilt_deg"].get<double>(), 0, kLandingDeg);
  std::filesystem::remove_all(dir);
}

TEST(OptimiseCli, RobustReportsTheEntryErrorItMinimised) {
  const auto dir = testing::FreshTempDir("salto_optimise_cli_robust");
  const std::string out = (dir / "robust.yaml").string();
  const auto r = RunCommand(
      Salto("optimise --body one_arm_diver --somersaults 1.5 --twists 2 --flight-time 1.7 "
            "--robust 20 --samples 8 --global-points 6 --local-starts 1 --local-evaluations 12 "
            "--free right_arm_abduction --json --out " +
            out));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["objective_name"], "entry_error");
  EXPECT_EQ(j["entry_error"]["samples"].get<int>(), 8);
  EXPECT_EQ(j["entry_error"]["mean"].get<double>(), j["objective"].get<double>());
  EXPECT_GT(j["objective"].get<double>(), 0);
  ASSERT_EQ(j["parameters"].size(), 3u);
  EXPECT_EQ(j["parameters"][2]["name"], "split");
  const nlohmann::json s = SimulateJson(out, dir);
  EXPECT_NEAR(std::abs(s["final"]["twists"].get<double>()), 2, kLandingTurns);
  std::filesystem::remove_all(dir);
}

// The shipped optimised example lands, and the command in its header makes it again. The local
// search stops once a step moves every parameter by less than OptimiseOptions::xtol (1e-4 of its
// range), so another build's rounding may move the optimum by about that much: the momentum and
// the stage ends agree to kOptimumAgreement (relative, and s).
constexpr double kOptimumAgreement = 1e-3;

TEST(OptimiseCli, TheShippedExampleIsWhatItsHeaderCommandMakes) {
  const auto dir = testing::FreshTempDir("salto_optimise_cli_example");
  const std::string file =
      std::string(SALTO_SOURCE_DIR) + "/examples/optimised_human_1.5_somersaults_4_twists.yaml";
  const std::string text = ReadFile(file);
  const size_t a = text.find('`'), b = text.find('`', a + 1);
  ASSERT_NE(b, std::string::npos) << "no command in the header";
  const std::string command = text.substr(a + 1, b - a - 1);
  ASSERT_EQ(command.rfind("salto optimise ", 0), 0u) << command;
  const std::string again = (dir / "again.yaml").string();
  const auto r = RunCommand(SaltoBinary() + command.substr(5) + " -q --out " + again);
  ASSERT_EQ(r.status, 0) << r.err;
  const Dive shipped = io::LoadDiveFile(file), made = io::LoadDiveFile(again);
  EXPECT_NEAR(shipped.L0_B.y(), made.L0_B.y(), kOptimumAgreement * made.L0_B.y());
  EXPECT_NEAR(shipped.duration, 1.85, 1e-12);
  const std::vector<double> x = shipped.motion.Breakpoints(0, shipped.duration),
                            y = made.motion.Breakpoints(0, made.duration);
  ASSERT_EQ(x.size(), y.size());
  for (size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(x[i], y[i], kOptimumAgreement);
  const nlohmann::json s = SimulateJson(file, dir);
  EXPECT_NEAR(s["final"]["somersaults"].get<double>(), 1.5, kLandingTurns);
  EXPECT_NEAR(std::abs(s["final"]["twists"].get<double>()), 4, kLandingTurns);
  EXPECT_NEAR(s["final"]["tilt_deg"].get<double>(), 0, kLandingDeg);
  std::filesystem::remove_all(dir);
}

TEST(OptimiseCli, BadRequestsExitTwoAndWriteNothing) {
  const auto dir = testing::FreshTempDir("salto_optimise_cli_bad");
  const std::string out = (dir / "never.yaml").string();
  const std::string base = "optimise --body one_arm_diver --flight-time 1.7 --out " + out + " ";
  const std::pair<std::string, std::string> cases[] = {
      {"--somersaults 1.5 --maximise twists --minimise tilt --free right_arm_abduction",
       "give one of"},
      {"--somersaults 1.5 --minimise tilt --free right_arm_abduction", "give --twists N"},
      {"--somersaults 1.5 --twists 2 --maximise twists --free right_arm_abduction",
       "leave out --twists"},
      {"--somersaults 1.5 --twists 2 --minimise tilt --free right_arm_abduction --robust 20",
       "not with --minimise"},
      {"--somersaults 1.5 --maximise twists --free right_arm_abduction --bounds "
       "right_arm_abduction=10",
       "COORD=LO:HI"},
      {"--somersaults 1.5 --maximise twists --free left_knee", "no such coordinate"},
      {"--code 5135D --minimise tilt --free right_arm_abduction", "5 half twists"},
      // --maximise twists with an odd code: refused with the number, not searched as whole
      {"--code 5135D --maximise twists --free right_arm_abduction",
       "5135D: no such dive: the optimiser's techniques return with the start action mirrored"},
      {"--somersaults 1.5 --twists 2 --minimise momentum --free right_arm_abduction "
       "--min-move-time 0.9 --max-move-time 0.5",
       "move times"},
      {"--somersaults 1.5 --maximise twists --free right_arm_abduction --move-timing own",
       "--move-timing"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = RunCommand(Salto(base + args));
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  }
  // a valid request that no technique meets: no such dive, with what was tried
  const auto r = RunCommand(
      Salto("optimise --body one_arm_diver --somersaults 1.5 --flight-time 0.3 --maximise twists "
            "--free right_arm_abduction --global-points 6 --out " +
            out));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no such dive"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace salto
