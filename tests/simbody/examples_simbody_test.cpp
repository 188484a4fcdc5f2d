// The shipped examples, designed dives included, against Simbody with prescribed motion.
#include <gtest/gtest.h>

#include <filesystem>

#include "salto/io/dive_file.hpp"
#include "salto/simulate.hpp"
#include "simbody/simbody_model.hpp"
#include "support/test_dives.hpp"

namespace salto {
namespace {

// As in simbody_test.cpp: both engines at ~1e-11 global error, so 1e-8 leaves a margin of
// ~1000 while a modelling difference shows at 1e-4 or more.
constexpr double kSimbodyAccuracy = 1e-12;
constexpr double kSaltoRtol = 1e-12;
constexpr double kOrientationTolerance = 1e-8;
constexpr double kMomentumTolerance = 1e-8;

// Examples whose motion Simbody can prescribe: every move profile is smooth (no linear moves,
// whose velocity jump would need an impulse) and no measured table (its second derivative is
// not exposed).
bool Prescribable(const Dive& dive) {
  for (const auto& spec : dive.motion.specs()) {
    if (spec.sampled) return false;
    for (const auto& m : spec.moves)
      if (m.profile == Profile::kLinear) return false;
  }
  return true;
}

TEST(ExamplesSimbodyTest, EveryPrescribableExampleAgreesWithSimbody) {
  int checked = 0;
  for (const auto& f : testing::ShippedExamples()) {
    const Dive dive = io::LoadDiveFile(f.string());
    if (!Prescribable(dive)) continue;
    SimulateOptions o;
    o.rtol = kSaltoRtol;
    const SimulationResult salto_run = Simulate(dive, o);
    const testing::SimbodyRun simbody = testing::SimulateWithSimbody(dive, kSimbodyAccuracy);
    EXPECT_LT(salto_run.q_WB.angularDistance(simbody.q_WB), kOrientationTolerance) << f;
    EXPECT_LT((salto_run.L_B - simbody.L_B).norm(), kMomentumTolerance * dive.L0_B.norm()) << f;
    ++checked;
  }
  // the default, the hand-made and designed one-arm dives, the designed human dives (2, 3 and
  // 4 twists), the human pike, the explicit one
  EXPECT_GE(checked, 9);
}

}  // namespace
}  // namespace salto
