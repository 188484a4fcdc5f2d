// Determinism (docs/robustness.md): the same input gives byte-identical results on every run.
// Each example is simulated three times by the salto command, with samples, JSON and CSV; the
// files must agree byte for byte. One simulation runs on one thread; scans (and batches, see
// tests/parallel_test.cpp) run on several and must give the same bytes for every thread count.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/run_command.hpp"
#include "support/test_dives.hpp"

namespace salto {
namespace {

using testing::ReadFile;
using testing::RunCommand;
using testing::SaltoBinary;

TEST(Determinism, EveryExampleGivesTheSameBytesThreeTimes) {
  const auto dir = testing::FreshTempDir("salto_determinism");
  const auto examples = testing::ShippedExamples();
  ASSERT_GE(examples.size(), 3u);
  for (const auto& example : examples) {
    std::string json[3], csv[3], out[3];
    const char* names[3][2] = {{"r0.json", "r0.csv"}, {"r1.json", "r1.csv"}, {"r2.json", "r2.csv"}};
    for (int run = 0; run < 3; ++run) {
      const std::string j = (dir / names[run][0]).string(), c = (dir / names[run][1]).string();
      const auto r = RunCommand(SaltoBinary() + " simulate " + example.string() +
                                " --samples 101 --json " + j + " --csv " + c);
      ASSERT_EQ(r.status, 0) << example << "\n" << r.err;
      json[run] = ReadFile(j);
      csv[run] = ReadFile(c);
      out[run] = r.out;
      ASSERT_FALSE(json[run].empty()) << example;
    }
    for (int run = 1; run < 3; ++run) {
      EXPECT_EQ(json[run], json[0]) << example << ": JSON of run " << run;
      EXPECT_EQ(csv[run], csv[0]) << example << ": CSV of run " << run;
      EXPECT_EQ(out[run], out[0]) << example << ": summary of run " << run;
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace salto

namespace salto {
namespace {

// The scan runs its points on threads: the CSV and the report must not depend on how many.
TEST(Determinism, ScanGivesTheSameBytesForEveryThreadCount) {
  const std::string scan = SaltoBinary() +
                           " scan --body one_arm_diver --l-min 50 --l-max 110 --l-step 15"
                           " --max-twists 3 --threads ";
  const testing::CommandResult one = RunCommand(scan + "1");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_NE(one.out.find("largest feasible number of twists: 2"), std::string::npos) << one.out;
  for (const char* threads : {"2", "3", "0"}) {
    const testing::CommandResult other = RunCommand(scan + threads);
    EXPECT_EQ(other.status, 0);
    EXPECT_EQ(other.out, one.out) << "threads " << threads;
  }
  // not a terminal: no progress bar
  EXPECT_EQ(one.err, "");
}

// On a terminal (a pseudo-terminal from script(1)) the scan draws its bar on stderr, and
// --no-progress turns it off.
TEST(Determinism, ScanDrawsAProgressBarOnlyOnATerminal) {
  if (RunCommand("command -v script").status != 0) GTEST_SKIP() << "script(1) not installed";
  const std::string scan = SaltoBinary() +
                           " scan --body one_arm_diver --l-min 50 --l-max 110 --l-step 15"
                           " --max-twists 2 --csv /dev/null";
  const testing::CommandResult bar = RunCommand("script -qec '" + scan + " >/dev/null' /dev/null");
  EXPECT_EQ(bar.status, 0) << bar.err;
  EXPECT_NE(bar.out.find("scan ["), std::string::npos) << bar.out;
  const testing::CommandResult none =
      RunCommand("script -qec '" + scan + " --no-progress >/dev/null' /dev/null");
  EXPECT_EQ(none.status, 0);
  EXPECT_EQ(none.out.find("scan ["), std::string::npos) << none.out;
}

}  // namespace
}  // namespace salto
