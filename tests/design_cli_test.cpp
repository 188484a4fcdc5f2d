// End-to-end tests of `salto design` and `salto scan`: real processes, real files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "salto/io/dive_file.hpp"
#include "salto/simulate.hpp"
#include "support/run_command.hpp"

namespace salto {
namespace {

using testing::ReadFile;
using testing::RunCommand;
using testing::SaltoBinary;

const std::string kSource = SALTO_SOURCE_DIR;

// A designed dive simulated by `salto simulate` lands within this of m somersaults and n
// twists (turns: the designer's 1e-6 rad contract is 1.6e-7 turns) and of zero tilt (deg).
constexpr double kLandingTurns = 1e-6 / (2 * std::numbers::pi);
constexpr double kLandingDeg = 1e-6 * 180 / std::numbers::pi;
// Two runs of the same design are the same computation: their numbers agree to rounding.
constexpr double kSameDesign = 1e-12;

std::string Salto(const std::string& args) { return SaltoBinary() + " " + args; }

std::filesystem::path TempDir() { return testing::FreshTempDir("salto_design_cli"); }

// Simulates a dive file with the CLI and returns the JSON results.
nlohmann::json SimulateJson(const std::string& file, const std::filesystem::path& dir) {
  const std::string json = (dir / "result.json").string();
  const auto r = RunCommand(Salto("simulate -q " + file + " --json " + json));
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(ReadFile(json));
}

void ExpectLands(const nlohmann::json& doc, double m, int n) {
  EXPECT_NEAR(doc["final"]["somersaults"].get<double>(), m, kLandingTurns);
  EXPECT_NEAR(std::abs(doc["final"]["twists"].get<double>()), n, kLandingTurns);
  EXPECT_NEAR(doc["final"]["tilt_deg"].get<double>(), 0, kLandingDeg);
}

TEST(DesignCli, WritesADiveFileThatSimulateReproduces) {
  const auto dir = TempDir();
  const std::string out = (dir / "dive.yaml").string();
  const auto r =
      RunCommand(Salto("design --body one_arm_diver --somersaults 1.5 --twists 2 "
                       "--flight-time 1.7 --out " +
                       out));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("l = 80.30107"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("tau3 (twisting)    0.846713"), std::string::npos) << r.out;
  const std::string text = ReadFile(out);
  // self-contained: explicit segments, no preset
  EXPECT_EQ(text.find("preset"), std::string::npos);
  EXPECT_NE(text.find("segments:"), std::string::npos);
  ExpectLands(SimulateJson(out, dir), 1.5, 2);
  const Dive dive = io::LoadDiveFile(out);
  EXPECT_NEAR(dive.duration, 1.7, 1e-12);
  EXPECT_NEAR(dive.L0_B.y(), 80.30107781, 1e-6);
  std::filesystem::remove_all(dir);
}

TEST(DesignCli, NoSuchDiveExitsTwoWithTheReasonAndWritesNothing) {
  const auto dir = TempDir();
  const std::string out = (dir / "never.yaml").string();
  const auto r =
      RunCommand(Salto("design --body one_arm_diver --somersaults 1.5 --twists 3 "
                       "--flight-time 1.7 --out " +
                       out));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("3 twists with 1.5 somersaults need at least 7.4"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("the flight is 1.700 s"), std::string::npos) << r.err;
  const auto u =
      RunCommand(Salto("design --body one_arm_diver --somersaults 1.5 --twists 4 "
                       "--flight-time 1.7 --out " +
                       out));
  EXPECT_EQ(u.status, 2);
  EXPECT_NE(u.err.find("makes at least 1.92"), std::string::npos) << u.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

TEST(DesignCli, BadOptionsExitTwoWithAMessageAndWriteNothing) {
  const auto dir = TempDir();
  const std::string out = (dir / "never.yaml").string();
  const std::string dive = kSource + "/examples/default.yaml";
  const std::string ok = " --somersaults 1.5 --twists 1 --flight-time 1.7 --out " + out;
  for (const std::string& args : std::vector<std::string>{
           "design --body one_arm_diver --somersaults 1.5 --twists 1 --flight-time 1.7",
           "design --somersaults 1.5 --twists 1 --flight-time 1.7 --out " + out,
           "design --body one_arm_diver --somersaults 0 --twists 1 --flight-time 1.7 --out " + out,
           "design --body one_arm_diver --somersaults 1.5 --twists -1 --flight-time 1.7 --out " +
               out,
           "design --body one_arm_diver --somersaults 1.5 --twists 1.5 --flight-time 1.7 --out " +
               out,
           "design --body one_arm_diver --somersaults 1.5 --twists 1 --flight-time 0 --out " + out,
           "design --body one_arm_diver --move-time 0" + ok,
           "design --body one_arm_diver --split 2" + ok,
           "design --body one_arm_diver --profile jerky" + ok,
           "design --body one_arm_diver --move right_arm_abduction:180" + ok,
           "design --body one_arm_diver --move right_arm_abduction:up:0" + ok,
           "design --body one_arm_diver --move elbow:180:0" + ok,
           "design --body /no/such/dive.yaml --move right_arm_abduction:180:0" + ok,
           "design --body " + dive + ok,  // a file body needs --move
           "design --body human --move right_shoulder_abduction:180:0" + ok,  // left arm down
       }) {
    const auto r = RunCommand(Salto(args));
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("salto: "), std::string::npos) << args;
    EXPECT_EQ(r.out, "") << args;
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

TEST(DesignCli, ABodyFromADiveFileWithItsMove) {
  const auto dir = TempDir();
  const std::string a = (dir / "a.yaml").string(), b = (dir / "b.yaml").string();
  const std::string args = " --somersaults 1.5 --twists 1 --flight-time 1.8 -q";
  ASSERT_EQ(RunCommand(Salto("design --body one_arm_diver --out " + a + args)).status, 0);
  const auto r = RunCommand(Salto("design --body " + kSource +
                                  "/examples/default.yaml --move right_arm_abduction:180:0 --out " +
                                  b + args));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");  // -q
  const Dive da = io::LoadDiveFile(a), db = io::LoadDiveFile(b);
  EXPECT_NEAR(da.L0_B.y(), db.L0_B.y(), kSameDesign * da.L0_B.y());
  EXPECT_NEAR(da.duration, db.duration, kSameDesign);
  ExpectLands(SimulateJson(b, dir), 1.5, 1);
  std::filesystem::remove_all(dir);
}

TEST(DesignCli, TheHumanPresetLands) {
  const auto dir = TempDir();
  const std::string out = (dir / "human.yaml").string();
  const auto r = RunCommand(
      Salto("design --body human --somersaults 1.5 --twists 1 --flight-time 1.7 --out " + out));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("(adjusted)"), std::string::npos) << r.out;
  ExpectLands(SimulateJson(out, dir), 1.5, 1);
  std::filesystem::remove_all(dir);
}

// A piked code on the human: the hips held piked before and after the twist (split 0.5 by
// default), opened to twist; the written file simulates to the code's somersaults and twists
// and regenerates from its header.
TEST(DesignCli, APikedCodeDesignsPikedOnTheHuman) {
  const auto dir = TempDir();
  const std::string out = (dir / "5154B.yaml").string();
  const auto r =
      RunCommand(Salto("design --body human --code 5154B --flight-time 1.85 --out " + out));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("human, piked; move"), std::string::npos) << r.out;
  ExpectLands(SimulateJson(out, dir), 2.5, 2);
  const Dive dive = io::LoadDiveFile(out);
  Eigen::VectorXd q(dive.body.num_coordinates()), v(dive.body.num_coordinates());
  dive.motion.Evaluate(0, q.data(), v.data());
  EXPECT_NEAR(q[dive.body.FindCoordinate("left_hip_flexion")], 110 * std::numbers::pi / 180, 1e-12);
  const std::string text = ReadFile(out);
  EXPECT_NE(text.find("salto design --body human --code 5154B --flight-time 1.85"),
            std::string::npos);
  // the tuck with twists: no stop-action length returns L_B onto the axis; refused with the
  // nearest approach
  const auto tuck = RunCommand(Salto("design --body human --code 5134C --flight-time 1.45 --out " +
                                     (dir / "never.yaml").string()));
  EXPECT_EQ(tuck.status, 2) << tuck.err;
  EXPECT_NE(tuck.err.find("the tucked technique's stop action does not bring L_B back onto the "
                          "somersault axis: at l = "),
            std::string::npos)
      << tuck.err;
  EXPECT_NE(tuck.err.find(" rad off the somersault axis"), std::string::npos) << tuck.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "never.yaml"));
  std::filesystem::remove_all(dir);
}

// A piked FIG double puts its twist in the somersault the code names: 820< twists in the
// first somersault, 802< in the second; the simulated file's twisting phase (the intervals in
// which a coordinate moves or the body twists) lies inside that somersault.
TEST(DesignCli, PikedFigDoublesTwistInTheNamedSomersault) {
  const auto dir = TempDir();
  for (const auto& [code, k] : std::vector<std::pair<std::string, int>>{{"820<", 1}, {"802<", 2}}) {
    const std::string out = (dir / "double.yaml").string();
    const auto r = RunCommand(Salto("design -q --body human --code '" + code + "'" +
                                    " --direction back --flight-time 1.9 --out " + out));
    ASSERT_EQ(r.status, 0) << code << r.err;
    const SimulationResult sim = Simulate(io::LoadDiveFile(out));
    EXPECT_NEAR(sim.angles.somersault, 4 * std::numbers::pi, 1e-6) << code;
    // the first and last intervals in which coordinates move: the start and the stop action
    double first = NAN, last = NAN;
    for (const IntervalSummary& iv : sim.intervals)
      if (!iv.moving.empty()) {
        if (std::isnan(first)) first = iv.angles_start.somersault;
        last = iv.angles_end.somersault;
      }
    const double turn = 2 * std::numbers::pi;
    EXPECT_GE(first, (k - 1) * turn - 1e-9) << code;
    EXPECT_LE(last, k * turn + 1e-9) << code;
  }
  std::filesystem::remove_all(dir);
}

// --start, --stop and --contact-tilt reach the designer: a contact twist alone, stopped by the
// right arm coming up (tests/technique_test.cpp designs the same dive in the library).
TEST(DesignCli, ActionsAndAContactTiltFromTheCommandLine) {
  const auto dir = TempDir();
  const std::string out = (dir / "contact.yaml").string();
  const auto r =
      RunCommand(Salto("design --body human --somersaults 1.5 --twists 2 --flight-time 2.0 "
                       "--move right_shoulder_abduction:0:0 --move left_shoulder_abduction:180:180 "
                       "--contact-tilt 6.245841 --stop right_shoulder_abduction:180:0:0.25 --out " +
                       out));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("contact tilt 6.24584 deg"), std::string::npos) << r.out;
  ExpectLands(SimulateJson(out, dir), 1.5, 2);
  EXPECT_GT(io::LoadDiveFile(out).L0_B.z(), 0);
  // malformed actions say what they expected
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--start left_hip_abduction:-20:0.1", "expected COORD:TO_DEG:AT_S:DURATION_S"},
           {"--stop right_shoulder_abduction:180:x:0.25", "expected a start in seconds"},
           {"--contact-tilt 95", "expected degrees in (-90, 90)"},
       }) {
    const auto bad =
        RunCommand(Salto("design --body human --somersaults 1.5 --twists 2 --flight-time 2 " +
                         args + " --out " + (dir / "never.yaml").string()));
    EXPECT_EQ(bad.status, 2) << args;
    EXPECT_NE(bad.err.find(message), std::string::npos) << args << "\n" << bad.err;
  }
  std::filesystem::remove_all(dir);
}

// A technique outside a coordinate's range of motion (docs/optimise.md, "Joint ranges") exits 2
// with the angle and the range in degrees and writes nothing, in design and in scan;
// --no-joint-ranges designs it, and the file's header repeats the flag.
TEST(DesignCli, JointRangesRefuseWithTheAngleAndTheRange) {
  const auto dir = TempDir();
  const std::string out = (dir / "past.yaml").string();
  const std::string args =
      " --body human --code 5132D --flight-time 1.7 --move right_shoulder_abduction:180:-30 "
      "--move left_shoulder_abduction:180:180 --out " +
      out;
  const auto refused = RunCommand(Salto("design" + args));
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_NE(refused.err.find("right_shoulder_abduction -30 deg (the twisting shape) is outside "
                             "the range of motion [-20, 180] deg"),
            std::string::npos)
      << refused.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  const auto hip =
      RunCommand(Salto("scan --body human --move right_shoulder_abduction:180:0 --move "
                       "left_hip_abduction:0:50 --l-min 80 --l-max 80"));
  EXPECT_EQ(hip.status, 2) << hip.err;
  EXPECT_NE(hip.err.find("left_hip_abduction 50 deg (the twisting shape) is outside the range of "
                         "motion [-20, 45] deg"),
            std::string::npos)
      << hip.err;
  EXPECT_EQ(hip.out, "");
  const auto allowed = RunCommand(Salto("design -q --no-joint-ranges" + args));
  ASSERT_EQ(allowed.status, 0) << allowed.err;
  EXPECT_NE(ReadFile(out).find("--move left_shoulder_abduction:180:180 --no-joint-ranges`"),
            std::string::npos);
  // the dive lands: 1.5 somersaults and 1 twist with the arm 30 deg across the body
  ExpectLands(SimulateJson(out, dir), 1.5, 1);
}

TEST(DesignCli, ScanWritesTheFigureAndTheLargestNumberOfTwists) {
  const auto dir = TempDir();
  const std::string csv = (dir / "scan.csv").string();
  const auto r =
      RunCommand(Salto("scan --l-min 60 --l-max 100 --l-step 20 --max-twists 3 --csv " + csv));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("# largest feasible number of twists: 2"), std::string::npos) << r.out;
  const std::string table = ReadFile(csv);
  EXPECT_EQ(table.substr(0, table.find('\n')),
            "twists,l,flight_time,pure_somersault,tau3,tau4,feasible");
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 13);  // header + 4 x 3 rows
  // a row of the scan is a design: design its flight and compare l
  std::istringstream rows(table);
  std::string line;
  std::getline(rows, line);
  int checked = 0;
  while (std::getline(rows, line)) {
    int n = 0, feasible = 0;
    double l = 0, T = 0, pure = 0, tau3 = 0, tau4 = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%d,%lf,%lf,%lf,%lf,%lf,%d", &n, &l, &T, &pure, &tau3,
                          &tau4, &feasible),
              7)
        << line;
    if (n != 2 || !feasible) continue;
    const std::string out = (dir / "row.yaml").string();
    char flight[32];
    std::snprintf(flight, sizeof flight, "%.17g", T);
    ASSERT_EQ(RunCommand(Salto("design --body one_arm_diver --somersaults 1.5 --twists 2 -q "
                               "--flight-time " +
                               std::string(flight) + " --out " + out))
                  .status,
              0);
    EXPECT_NEAR(io::LoadDiveFile(out).L0_B.y(), l, 1e-7 * l);
    ++checked;
  }
  EXPECT_EQ(checked, 3);
  // without --csv the table goes to standard output, the report as comment lines
  const auto s = RunCommand(Salto("scan --l-min 80 --l-max 80 --max-twists 1"));
  ASSERT_EQ(s.status, 0) << s.err;
  EXPECT_EQ(s.out.rfind("twists,l,flight_time", 0), 0u) << s.out;
  EXPECT_NE(s.out.find("\n0,80,"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("\n1,80,"), std::string::npos) << s.out;
  std::filesystem::remove_all(dir);
}

TEST(DesignCli, ScanRejectsBadOptions) {
  const auto dir = TempDir();
  const std::string csv = (dir / "never.csv").string();
  for (const std::string& args :
       {"scan --l-step 0 --csv " + csv, "scan --l-min 100 --l-max 50 --csv " + csv,
        "scan --somersaults -1 --csv " + csv, "scan --max-twists -2 --csv " + csv,
        "scan --flight-min 2 --flight-max 1 --csv " + csv, "scan --body nowhere.yaml --csv " + csv,
        std::string("scan --bogus")}) {
    const auto r = RunCommand(Salto(args));
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("salto: "), std::string::npos) << args;
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

// A dive file's text without its comment lines and its name: the dive itself.
std::string DiveText(const std::string& file) {
  std::istringstream in(ReadFile(file));
  std::string line, text;
  while (std::getline(in, line))
    if (line.rfind("#", 0) != 0 && line.rfind("name:", 0) != 0) text += line + "\n";
  return text;
}

// The first line of a designed file's header names the command that makes it again.
std::string HeaderCommand(const std::string& file) {
  const std::string text = ReadFile(file);
  const size_t a = text.find("`salto "), b = text.find('`', a + 1);
  return a == std::string::npos || b == std::string::npos ? "" : text.substr(a + 7, b - a - 7);
}

// A dive's own name (with a quote in it) is part of the header's command: the command makes the
// same file again, name and all.
TEST(DesignCli, TheHeaderCommandKeepsTheName) {
  const auto dir = TempDir();
  const std::string out = (dir / "named.yaml").string();
  ASSERT_EQ(RunCommand(Salto("design -q --body one_arm_diver --somersaults 1.5 --twists 1 "
                             "--flight-time 1.7 --name \"Anna's full\" --out " +
                             out))
                .status,
            0);
  EXPECT_EQ(io::LoadDiveFile(out).name, "Anna's full");
  const std::string command = HeaderCommand(out);
  EXPECT_NE(command.find(" --name 'Anna'\\''s full'"), std::string::npos) << command;
  const std::string again = (dir / "again.yaml").string();
  ASSERT_EQ(RunCommand(Salto(command + " -q --out " + again)).status, 0);
  EXPECT_EQ(ReadFile(out), ReadFile(again));
  std::filesystem::remove_all(dir);
}

// The human preset's arm action cannot twist 3 times in 1.5 somersaults in 1.7 s (it needs
// 15.5 s): the designer searches on and designs 5136D with the second technique of its list,
// says which and why, and the header's command (no --move) makes the same file again.
TEST(DesignCli, TheSearchChoosesTheFirstTechniqueThatLands) {
  const auto dir = TempDir();
  const std::string out = (dir / "5136D.yaml").string();
  const auto r =
      RunCommand(Salto("design --body human --code 5136D --flight-time 1.7 --out " + out));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("technique          arms from a T, the right one across the hips, the "
                       "2nd of the 3 techniques the body's coordinates allow, tried in order; "
                       "the right arm down from overhead: no such dive: 3 twists with 1.5 "
                       "somersaults need at least 15.542 s of flight"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("move right_shoulder_abduction 90 -> -20 deg, left_shoulder_abduction 90 "
                       "-> 180 deg"),
            std::string::npos)
      << r.out;
  EXPECT_NE(ReadFile(out).find("\n# Technique: arms from a T"), std::string::npos);
  ExpectLands(SimulateJson(out, dir), 1.5, 3);
  const std::string again = (dir / "again.yaml").string();
  ASSERT_EQ(RunCommand(Salto(HeaderCommand(out) + " -q --out " + again)).status, 0);
  EXPECT_EQ(ReadFile(out), ReadFile(again));
  // with the technique given (--move) there is no search: the preset's refusal stands
  const auto given = RunCommand(
      Salto("design --body human --code 5136D --flight-time 1.7 --move "
            "right_shoulder_abduction:180:0 --move left_shoulder_abduction:180:180 --out " +
            (dir / "never.yaml").string()));
  EXPECT_EQ(given.status, 2) << given.err;
  EXPECT_NE(given.err.find("need at least 15.542 s of flight"), std::string::npos) << given.err;
  EXPECT_EQ(given.err.find("other techniques"), std::string::npos) << given.err;
}

TEST(DesignCli, ACodeAndTheExplicitOptionsDesignTheSameDive) {
  const auto dir = TempDir();
  const std::string a = (dir / "code.yaml").string(), b = (dir / "explicit.yaml").string();
  const auto r =
      RunCommand(Salto("design --body one_arm_diver --code 5132D --flight-time 1.7 --out " + a));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("5132D: forward 1½ somersaults with 1 twist, free"), std::string::npos)
      << r.out;
  ASSERT_EQ(RunCommand(Salto("design -q --body one_arm_diver --somersaults 1.5 --twists 1 "
                             "--flight-time 1.7 --out " +
                             b))
                .status,
            0);
  EXPECT_EQ(DiveText(a), DiveText(b));
  EXPECT_EQ(HeaderCommand(a), "design --body one_arm_diver --code 5132D --flight-time 1.7");
  std::filesystem::remove_all(dir);
}

// A back code somersaults backward: L_B(0) = (0, -l, 0). salto measures the somersault about
// l_W, so it counts +m, and the twist angle starts at pi (the frame W' has x' = -x_W): a full
// twist reads 0.5 - 1 = -0.5 turns at the end.
TEST(DesignCli, BackCodesTurnBackwardAndRegenerateFromTheirHeader) {
  const auto dir = TempDir();
  const std::string out = (dir / "full.yaml").string();
  const auto r =
      RunCommand(Salto("design --body one_arm_diver --code 42/ --flight-time 1.7 --out " + out));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("42/: back somersault with 1 twist, straight: full"), std::string::npos)
      << r.out;
  const Dive dive = io::LoadDiveFile(out);
  EXPECT_LT(dive.L0_B.y(), 0);
  EXPECT_EQ(dive.L0_B.x(), 0);
  EXPECT_EQ(dive.L0_B.z(), 0);
  const nlohmann::json doc = SimulateJson(out, dir);
  EXPECT_NEAR(doc["final"]["somersaults"].get<double>(), 1, kLandingTurns);
  EXPECT_NEAR(std::abs(doc["final"]["twists"].get<double>() - 0.5), 1, kLandingTurns);
  EXPECT_NEAR(doc["final"]["tilt_deg"].get<double>(), 0, kLandingDeg);
  // the header's command makes the same file
  const std::string again = (dir / "again.yaml").string();
  ASSERT_EQ(RunCommand(Salto(HeaderCommand(out) + " -q --out " + again)).status, 0);
  EXPECT_EQ(ReadFile(out), ReadFile(again));
  // a FIG code placed in its second somersault: the pure somersault comes first (split 1)
  const std::string late = (dir / "full_out.yaml").string();
  const auto f =
      RunCommand(Salto("design --body one_arm_diver --code 802/ --flight-time 1.7 --out " + late));
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_NE(f.out.find("the twist in the 2nd somersault (split 1)"), std::string::npos) << f.out;
  EXPECT_NE(f.out.find("tau5 (somersault)  0.000000000 s"), std::string::npos) << f.out;
  EXPECT_NEAR(SimulateJson(late, dir)["final"]["somersaults"].get<double>(), 2, kLandingTurns);
  // --direction turns a FIG code the other way
  ASSERT_EQ(RunCommand(Salto("design -q --body one_arm_diver --code 42/ --direction forward "
                             "--flight-time 1.7 --out " +
                             late))
                .status,
            0);
  EXPECT_GT(io::LoadDiveFile(late).L0_B.y(), 0);
  std::filesystem::remove_all(dir);
}

TEST(DesignCli, MalformedAndRefusedCodesExitTwoWithTheReason) {
  const auto dir = TempDir();
  const std::string out = " --flight-time 1.7 --out " + (dir / "never.yaml").string();
  struct Case {
    std::string args, message;
  };
  for (const Case& c : std::vector<Case>{
           // the parser's messages
           {"--code 5X36D",
            "salto: 5X36D: the second character must be the direction, 1 forward, 2 back"},
           {"--code 107b", "did you mean 107B?"},
           // what the designer cannot make, with the reason in numbers
           {"--code 41/", "1 half twist (0.5 twists) cannot end on the somersault axis"},
           {"--code 5233D", "deg from the axis after the move back"},
           {"--code 5253B",
            "the piked somersault needs a somersault shape that turns with at "
            "most 0.8 of the moment of the shape it twists in"},
           {"--code 205C", "somersault shape has I_yy = 15.428 kg m^2, 1.13 of the twisting"},
           {"--code 822/", "twists in 2 somersaults (1 + 1 twists)"},
           {"--code 804/", "the twisting phase (the move, stage 3 and the move back) takes 1.2"},
           // options that do not go together
           {"--code 5132D --somersaults 1.5", "leave out --somersaults and --twists"},
           {"--somersaults 1.5", "give --code CODE, or --somersaults M and --twists N"},
           {"--code 5132D --direction back", "5132D is a World Aquatics dive number"},
           {"--code 802/ --split 0.5", "places the twist in the 2nd somersault"},
           {"--code 42/ --direction sideways", "--direction"},
       }) {
    const auto r = RunCommand(Salto("design --body one_arm_diver " + c.args + out));
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(r.out, "") << c.args;
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

// The shipped designed examples land as their names say, and `salto design` with the
// arguments in their header makes them again.
TEST(DesignCli, ShippedDesignedExamplesLandAndRegenerate) {
  struct Example {
    const char* file;
    const char* body;
    double m;
    int n;
    double T;
    const char* moves;  // the technique's --move options, "" for the preset's own
  };
  const auto dir = TempDir();
  for (const Example& e :
       {Example{"designed_1.5_somersaults_1_twists.yaml", "one_arm_diver", 1.5, 1, 1.7, ""},
        Example{"designed_1.5_somersaults_2_twists.yaml", "one_arm_diver", 1.5, 2, 1.7, ""},
        Example{"designed_human_1.5_somersaults_2_twists.yaml", "human", 1.5, 2, 1.7, ""},
        Example{"designed_human_1.5_somersaults_3_twists.yaml", "human", 1.5, 3, 1.7,
                "--move right_shoulder_abduction:90:-20 --move left_shoulder_abduction:90:180"},
        Example{"designed_human_1.5_somersaults_4_twists.yaml", "human", 1.5, 4, 1.9,
                "--move right_shoulder_abduction:90:-20 --move left_shoulder_abduction:90:180 "
                "--move left_hip_abduction:0:-20"}}) {
    const std::string file = kSource + "/examples/" + e.file;
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    ExpectLands(SimulateJson(file, dir), e.m, e.n);
    const std::string again = (dir / "again.yaml").string();
    char args[512];
    std::snprintf(args, sizeof args,
                  "design -q --body %s --somersaults %g --twists %d --flight-time %g %s --out ",
                  e.body, e.m, e.n, e.T, e.moves);
    ASSERT_EQ(RunCommand(Salto(args + again)).status, 0) << e.file;
    const Dive shipped = io::LoadDiveFile(file), made = io::LoadDiveFile(again);
    EXPECT_NEAR(shipped.L0_B.y(), made.L0_B.y(), 1e-9 * made.L0_B.y()) << e.file;
    EXPECT_NEAR(shipped.duration, made.duration, 1e-12) << e.file;
    const std::vector<double> a = shipped.motion.Breakpoints(0, shipped.duration),
                              b = made.motion.Breakpoints(0, made.duration);
    ASSERT_EQ(a.size(), b.size()) << e.file;
    for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-9) << e.file;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace salto

namespace salto {
namespace {

// salto scan --code scans the code's somersaults and says what flight its twists need; the
// minimum flight it reports is the one a scan by --somersaults gives for that row.
TEST(DesignCli, ScanByCodeSaysWhatFlightTheTwistsNeed) {
  const std::string grid = " --l-min 60 --l-max 100 --l-step 20";
  const auto coded = RunCommand(Salto("scan --code 5132D" + grid));
  ASSERT_EQ(coded.status, 0) << coded.err;
  const auto plain = RunCommand(Salto("scan --somersaults 1.5" + grid));
  ASSERT_EQ(plain.status, 0) << plain.err;
  // the same table: 5132D is 1.5 somersaults, and its one twist is within the default rows
  EXPECT_EQ(coded.out.substr(0, coded.out.find("# 5132D:")), plain.out);
  const size_t at = coded.out.find("# 5132D: forward 1½ somersaults with 1 twist, free: ");
  ASSERT_NE(at, std::string::npos) << coded.out;
  EXPECT_NE(coded.out.find("needs at least ", at), std::string::npos) << coded.out;
  // a FIG code (one somersault with two twists, taken forward) and its row
  const auto fig = RunCommand(Salto("scan --code 44/ --direction forward --l-min 100 --l-max 100"));
  ASSERT_EQ(fig.status, 0) << fig.err;
  EXPECT_NE(fig.out.find("\n2,100,"), std::string::npos) << fig.out;
  EXPECT_NE(fig.out.find("# 44/: "), std::string::npos) << fig.out;
}

// Every code the designer takes scans: piked and tucked on the human (its somersault shape),
// backward, half twists (rows every half twist; odd ones refused with the designer's number
// under the mirrored stop), and FIG codes that twist in a later somersault.
TEST(DesignCli, ScanDrawsEveryCodeTheDesignerTakes) {
  const std::string grid = " --l-min 100 --l-max 100 --max-twists 2 --body human";
  // back 2.5 somersaults with 1.5 twists, piked: rows 0, 0.5, ..., 2; the 0-twist row is the
  // pike's pure somersault, shorter than the layout's at the same l
  const auto piked = RunCommand(Salto("scan --code 5253B" + grid));
  ASSERT_EQ(piked.status, 0) << piked.err;
  EXPECT_NE(piked.out.find("# 2.5 somersaults backward, human, piked;"), std::string::npos)
      << piked.out;
  EXPECT_NE(piked.out.find("\n1.5,100,nan,nan,nan,nan,0\n"), std::string::npos) << piked.out;
  EXPECT_NE(piked.out.find("\n2,100,"), std::string::npos) << piked.out;
  EXPECT_NE(piked.out.find("# 5253B: back 2½ somersaults with 1½ twists, pike: "),
            std::string::npos)
      << piked.out;
  EXPECT_NE(piked.out.find("3 half twists (1.5 twists) cannot end on the somersault axis"),
            std::string::npos);
  const auto layout = RunCommand(Salto("scan --somersaults 2.5" + grid));
  ASSERT_EQ(layout.status, 0) << layout.err;
  double T_pike = 0, T_layout = 0;
  ASSERT_EQ(std::sscanf(piked.out.c_str() + piked.out.find("\n0,100,"), "\n0,100,%lf", &T_pike), 1);
  ASSERT_EQ(std::sscanf(layout.out.c_str() + layout.out.find("\n0,100,"), "\n0,100,%lf", &T_layout),
            1);
  EXPECT_LT(T_pike, 0.8 * T_layout);
  // backward whole twists: a flight range found
  const auto back = RunCommand(Salto("scan --code 5232D" + grid));
  ASSERT_EQ(back.status, 0) << back.err;
  EXPECT_NE(back.out.find("# 1.5 somersaults backward,"), std::string::npos) << back.out;
  EXPECT_NE(back.out.find("# 5232D: back 1½ somersaults with 1 twist, free: needs at least "),
            std::string::npos)
      << back.out;
  // a FIG double with its twist in the second somersault
  const auto fig = RunCommand(Salto(
      "scan --code 802/ --direction forward --l-min 100 --l-max 100 --max-twists 1 --body human"));
  ASSERT_EQ(fig.status, 0) << fig.err;
  EXPECT_NE(fig.out.find("the twist in the 2nd somersault does not change the curve"),
            std::string::npos)
      << fig.out;
}

TEST(DesignCli, ScanRefusesCodesItCannotDraw) {
  struct Case {
    std::string args, message;
  };
  for (const Case& c : std::vector<Case>{
           {"--code 5X36D", "the second character must be the direction"},
           {"--code 5253B", "the piked somersault needs a somersault shape"},
           {"--code 5132D --somersaults 1.5", "leave out --somersaults"},
           {"--code 5136D --max-twists 2", "5136D has 3 twists"},
           {"--code 5337D --max-twists 3", "5337D has 3.5 twists; give at least 4"},
           {"--direction back", "--direction goes with a FIG --code"},
       }) {
    const auto r = RunCommand(Salto("scan " + c.args + " --l-min 80 --l-max 80"));
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(r.out, "") << c.args;
  }
}

}  // namespace
}  // namespace salto
