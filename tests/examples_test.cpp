// The shipped examples run as they are and do what their comments claim.
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

#include "salto/io/dive_file.hpp"
#include "salto/simulate.hpp"
#include "support/test_dives.hpp"

namespace salto {
namespace {

const std::string kExamples = std::string(SALTO_SOURCE_DIR) + "/examples/";
// The designed examples were tuned to ~1e-9 in their timings; their counts hold to 1e-6 turns.
constexpr double kDesignTolerance = 1e-6;

SimulationResult SimulateExample(const std::string& file) {
  return Simulate(io::LoadDiveFile(kExamples + file));
}

TEST(Examples, DefaultIsAThreeTwistSomersaultEndingOnTheSomersaultAxis) {
  const SimulationResult r = SimulateExample("default.yaml");
  EXPECT_NEAR(r.twists(), 3.0, kDesignTolerance);
  EXPECT_NEAR(r.somersaults(), 1.62, 0.01);
  EXPECT_NEAR(r.angles.tilt, 0, 1e-6);
  EXPECT_LT(std::hypot(r.L_B.x(), r.L_B.z()), 1e-6 * r.L_B.norm());
  EXPECT_NEAR(r.max_tilt * 180 / std::numbers::pi, 9.66, 0.01);
  ASSERT_EQ(r.intervals.size(), 3u);  // tau2, tau3, tau4 (tau1 = tau5 = 0)
}

TEST(Examples, OneAndAHalfSomersaultsWithTwoTwistsIsExact) {
  const SimulationResult r = SimulateExample("one_arm_1.5_somersaults_2_twists.yaml");
  EXPECT_NEAR(r.somersaults(), 1.5, kDesignTolerance);
  EXPECT_NEAR(r.twists(), 2.0, kDesignTolerance);
  EXPECT_NEAR(r.angles.tilt, 0, 1e-6);
}

TEST(Examples, HumanPikeDoesTwoAndAHalfSomersaultsWithoutTwist) {
  const SimulationResult r = SimulateExample("human_pike_two_and_half.yaml");
  EXPECT_NEAR(r.somersaults(), 2.5, 1e-5);
  EXPECT_NEAR(r.twists(), 0, 1e-12);  // a symmetric body moving symmetrically cannot twist
  EXPECT_NEAR(r.max_tilt, 0, 1e-12);
  // piking lowers the somersault inertia: the pike stage has the highest mean energy
  double layout = r.intervals.front().mean_energy, pike = 0;
  for (const auto& iv : r.intervals) pike = std::max(pike, iv.mean_energy);
  EXPECT_GT(pike, 2 * layout);
}

TEST(Examples, MeasuredArmMotionTwists) {
  const SimulationResult r = SimulateExample("measured_arm.yaml");
  EXPECT_GT(std::abs(r.twists()), 1.0);
  // the measured table ends at 0.4 s: an interval boundary
  EXPECT_NEAR(r.intervals.front().end, 0.4, 1e-12);
}

// Every example loads, simulates, and gives the same result after `expand`.
TEST(Examples, AllRunAndSurviveExpansion) {
  int count = 0;
  for (const auto& f : testing::ShippedExamples()) {
    ++count;
    const Dive dive = io::LoadDiveFile(f.string());
    const SimulationResult a = Simulate(dive);
    const Dive again = io::ParseDive(io::CanonicalDiveYaml(dive), "expanded");
    const SimulationResult b = Simulate(again);
    EXPECT_LT(a.q_WB.angularDistance(b.q_WB), 1e-13) << f;
    EXPECT_LT(a.diagnostics.momentum_drift, 1e-8) << f;
  }
  EXPECT_GE(count, 5);
}

}  // namespace
}  // namespace salto
