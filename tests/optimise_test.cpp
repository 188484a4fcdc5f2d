// The technique optimiser and the Monte Carlo of timing errors (include/salto/design/
// optimise.hpp, timing_errors.hpp): optima land, are no worse than the presets and than their
// neighbours, do not depend on the thread count; the effort's closed form agrees with the
// motion; bad options say why.
#include "salto/design/optimise.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <numbers>
#include <string>

#include "design/first_design.hpp"
#include "salto/design/timing_errors.hpp"
#include "salto/presets/human.hpp"
#include "salto/presets/one_arm_diver.hpp"
#include "salto/simulate.hpp"
#include "support/test_dives.hpp"

namespace salto::design {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;
// The designer's contract: a designed dive lands to this (rad), whatever technique it was given.
constexpr double kLanding = 1e-6;
// A local optimum's neighbours (one parameter moved by 2 % of its range, inside the box) are
// no better than it by more than the designer's solve noise on l and the tilt (relative).
constexpr double kNeighbourSlack = 1e-7;

using salto::testing::HumanBody;
using salto::testing::OneArm;

void ExpectLands(const Dive& dive, double m, int n) {
  const SimulationResult r = Simulate(dive);
  EXPECT_NEAR(r.angles.somersault, 2 * kPi * m, kLanding);
  EXPECT_NEAR(std::abs(r.angles.twist - r.intervals.front().angles_start.twist), 2 * kPi * n,
              kLanding);
  EXPECT_LT(std::abs(r.angles.tilt), kLanding);
  EXPECT_LT(std::hypot(r.L_B.x(), r.L_B.z()) / r.L_B.norm(), kLanding);
}

OptimiseOptions OneArmMomentum() {
  OptimiseOptions o;
  o.objective = Objective::kMomentum;
  o.target = {1.5, 2, 1.7};
  o.free = {"right_arm_abduction"};
  return o;
}

// The technique at parameter values x (the layout of OneArmMomentum: to, move_time).
Technique OneArmAt(double to, double move_time) {
  Technique t = OneArmTechnique(move_time);
  t.changes[0].to = to;
  return t;
}

TEST(Optimise, LeastMomentumLandsAndBeatsThePresetAndItsNeighbours) {
  const OptimiseOptions o = OneArmMomentum();
  const OptimiseResult r = Optimise(OneArm(), OneArmTechnique(), o, {1, {}});
  ASSERT_EQ(r.parameters.size(), 2u);
  EXPECT_EQ(r.parameters[0].name, "right_arm_abduction.to");
  EXPECT_EQ(r.parameters[1].name, "move_time");
  EXPECT_EQ(r.design.target.twists, 2);
  EXPECT_DOUBLE_EQ(r.value, r.design.l);
  ExpectLands(r.design.dive, 1.5, 2);
  // the preset's technique is the first global point: the optimum is no worse
  const Design preset = DesignDive(OneArm(), OneArmTechnique(), o.target);
  EXPECT_LE(r.value, preset.l);
  // no neighbour inside the box does better (an independent look at local optimality)
  const double to = r.parameters[0].value, tau = r.parameters[1].value;
  for (const auto& [dto, dtau] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
    const double to2 = std::clamp(to + dto * 0.02 * 200 * kDeg, -20 * kDeg, kPi);
    const double tau2 = std::clamp(tau + dtau * 0.02 * 0.3, 0.2, 0.5);
    if (to2 == to && tau2 == tau) continue;
    // the least l lies where the dive stops fitting the flight: neighbours past it are no dive
    try {
      const Design n = DesignDive(OneArm(), OneArmAt(to2, tau2), o.target);
      EXPECT_GE(n.l, r.value * (1 - kNeighbourSlack)) << to2 << " " << tau2;
    } catch (const DesignError& e) {
      EXPECT_EQ(e.kind(), DesignError::Kind::kFlightTooShort) << e.what();
    }
  }
  EXPECT_EQ(r.evaluations, static_cast<int>(r.history.size()));
}

// Two runs of one search (on different thread counts) made the same evaluations, in order, and
// found the same value.
void ExpectTheSameSearch(const OptimiseResult& a, const OptimiseResult& b) {
  ASSERT_EQ(a.history.size(), b.history.size());
  for (size_t i = 0; i < a.history.size(); ++i) {
    EXPECT_EQ(a.history[i].x, b.history[i].x) << i;
    EXPECT_EQ(a.history[i].feasible, b.history[i].feasible) << i;
    if (a.history[i].feasible) {
      EXPECT_EQ(a.history[i].objective, b.history[i].objective) << i;
    }
  }
  EXPECT_EQ(a.value, b.value);
}

TEST(Optimise, TheResultDoesNotDependOnTheThreadCount) {
  OptimiseOptions o = OneArmMomentum();
  o.objective = Objective::kEffort;
  const OptimiseResult a = Optimise(OneArm(), OneArmTechnique(), o, {1, {}});
  const OptimiseResult b = Optimise(OneArm(), OneArmTechnique(), o, {3, {}});
  ExpectTheSameSearch(a, b);
  EXPECT_EQ(a.design.l, b.design.l);
}

// The integral of the squared joint rates over the dive, by the midpoint rule on each of the five
// stages between `ends` (20000 points each: the rates' kinks lie on the stage ends).
double SquaredRatesByMidpoints(const Dive& d, const double (&ends)[6]) {
  std::vector<double> q(d.body.num_coordinates()), qdot(q.size());
  double sum = 0;
  for (int k = 0; k + 1 < 6; ++k) {
    const int steps = 20000;
    const double dt = (ends[k + 1] - ends[k]) / steps;
    for (int i = 0; i < steps; ++i) {
      d.motion.Evaluate(ends[k] + (i + 0.5) * dt, q.data(), qdot.data());
      for (double v : qdot) sum += v * v * dt;
    }
  }
  return sum;
}

TEST(Optimise, TheEffortsClosedFormIsTheIntegralOfTheSquaredJointRates) {
  for (Profile profile : {Profile::kCosine, Profile::kQuintic, Profile::kLinear}) {
    Technique t = HumanTechnique(0.3);
    t.profile = profile;
    t.changes.push_back({"left_hip_abduction", 0, -0.3});
    const Timings timings{0.1, 0.3, 0.5, 0.27, 0.2};
    const Dive d = BuildDive(HumanBody(), t, 70, timings, "effort");
    // midpoint rule on the motion's rates, stage by stage (the linear profile's rate jumps at
    // the stage ends): error ~ dt^2 times the squared rate's second derivative, ~1e-9 relative
    const double ends[] = {0, 0.1, 0.4, 0.9, 1.17, 1.37};
    const double sum = SquaredRatesByMidpoints(d, ends);
    EXPECT_NEAR(Effort(t, 0.3, 0.27), sum, 1e-6 * sum) << ProfileName(profile);
  }
}

// Moves of their own timing (MoveTiming::kEach): the start action's moves scaled to tau2, the
// stop action's (the start mirrored, or its own) to tau4; the same quadrature of the rates.
TEST(Optimise, TheEffortOfMovesWithTheirOwnTimingIsTheIntegralOfTheSquaredJointRates) {
  for (bool own_stop : {false, true}) {
    Technique t = HumanTechnique(0.2);
    t.start = {{"left_hip_abduction", -0.3, 0.15, 0.25, Profile::kQuintic},
               {"right_elbow_flexion", 0.8, 0.0, 0.3, Profile::kCosine}};
    if (own_stop)
      t.stop = {{"right_shoulder_abduction", kPi, 0.0, 0.3, Profile::kCosine},
                {"left_hip_abduction", 0.0, 0.1, 0.2, Profile::kCosine},
                {"right_elbow_flexion", 0.0, 0.05, 0.15, Profile::kQuintic}};
    std::string why;
    ASSERT_TRUE(t.IsValid(HumanBody(), &why)) << why;
    const double tau2 = 0.5, tau4 = 0.36;  // the actions' own lengths are 0.4 and 0.4 or 0.3
    const Timings timings{0.1, tau2, 0.5, tau4, 0.2};
    const Dive d = BuildDive(HumanBody(), t, 70, timings, "effort");
    // midpoint rule as above; the rates are continuous (cosine and quintic moves), so the
    // kinks of the squared rate inside an action cost O(dt^2) too
    const double ends[] = {0, 0.1, 0.1 + tau2, 0.6 + tau2, 0.6 + tau2 + tau4, 0.8 + tau2 + tau4};
    const double sum = SquaredRatesByMidpoints(d, ends);
    EXPECT_NEAR(Effort(t, tau2, tau4), sum, 1e-6 * sum) << own_stop;
  }
}

// Each move's own start and duration as parameters: the technique found is what its parameters
// say, it lands, no worse than the base technique, the same for every thread count.
TEST(Optimise, MovesOfTheirOwnTimingAreParametersAndTheResultDoesNotDependOnTheThreads) {
  OptimiseOptions o;
  o.objective = Objective::kEffort;
  o.target = {1.5, 2, 1.85};
  o.free = {"right_shoulder_abduction", "left_shoulder_abduction"};
  o.move_timing = MoveTiming::kEach;
  o.global_points = 12;
  o.local_starts = 1;
  o.local_evaluations = 25;
  const OptimiseResult a = Optimise(HumanBody(), HumanTechnique(), o, {1, {}});
  const OptimiseResult b = Optimise(HumanBody(), HumanTechnique(), o, {3, {}});
  ExpectTheSameSearch(a, b);
  std::vector<std::string> names;
  for (const OptimiseParameter& p : a.parameters) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{
                       "right_shoulder_abduction.to", "shoulder_abduction.from",
                       "left_shoulder_abduction.to", "right_shoulder_abduction.duration",
                       "left_shoulder_abduction.duration", "left_shoulder_abduction.at"}));
  // durations within the bounds, and the start moves carry them (the earliest at 0)
  const double right = a.parameters[3].value, left = a.parameters[4].value,
               offset = a.parameters[5].value;
  EXPECT_GE(std::min(right, left), o.min_move_time);
  EXPECT_LE(std::max(right, left), o.max_move_time);
  ASSERT_EQ(a.technique.start.size(), 2u);
  for (const ShapeChange& c : a.technique.changes) EXPECT_EQ(c.from, c.to) << c.coordinate;
  const ActionMove& r = a.technique.start[0];
  const ActionMove& l = a.technique.start[1];
  EXPECT_EQ(r.coordinate, "right_shoulder_abduction");
  EXPECT_EQ(r.duration, right);
  EXPECT_EQ(l.duration, left);
  EXPECT_NEAR(l.at - r.at, offset, 1e-15);
  EXPECT_EQ(std::min(l.at, r.at), 0.0);
  ExpectLands(a.design.dive, 1.5, 2);
  EXPECT_NEAR(a.value, Effort(a.technique, a.design.timings.tau2, a.design.timings.tau4),
              1e-12 * a.value);
  // the base technique (the preset's one move, at = 0, equal durations) is the first point
  const Design preset = DesignDive(HumanBody(), HumanTechnique(), o.target);
  EXPECT_LE(a.value, Effort(HumanTechnique(), preset.timings.tau2, preset.timings.tau4));
  // the shared timing's search comes first and its optimum is a point of the own timings'
  // search: no worse than it, up to the rounding of the same motion written as start moves
  OptimiseOptions shared_options = o;
  shared_options.move_timing = MoveTiming::kShared;
  const OptimiseResult shared = Optimise(HumanBody(), HumanTechnique(), shared_options, {1, {}});
  ASSERT_GT(a.history.size(), shared.history.size());
  for (size_t i = 0; i < shared.history.size(); ++i)
    EXPECT_EQ(a.history[i].stage, "shared_" + shared.history[i].stage) << i;
  EXPECT_LE(a.value, shared.value * (1 + 1e-9));
}

// The check of the issue: the most twists in 1.5 somersaults and 1.85 s for the human, with
// the arms in the frontal plane and the left leg free to cross.
TEST(Optimise, TheHumanMakesFourTwistsInOneAndAHalfSomersaultsFromTenMetres) {
  OptimiseOptions o;
  o.objective = Objective::kTwists;
  o.target = {1.5, 0, 1.85};
  o.free = {"right_shoulder_abduction", "left_shoulder_abduction", "left_hip_abduction"};
  const OptimiseResult r = Optimise(HumanBody(), HumanTechnique(), o, {0, {}});
  const int n = r.design.target.twists;
  EXPECT_GE(n, 4);
  ExpectLands(r.design.dive, 1.5, n);
  ASSERT_FALSE(r.twists_steps.empty());
  EXPECT_EQ(r.twists_steps.back().twists, n);
  EXPECT_TRUE(r.twists_steps.back().lands);
  EXPECT_TRUE(r.twists_steps.back().designed);
  // the value is the best technique's minimum flight, independently recomputed
  const MinimumFlight f = FindMinimumFlight(HumanBody(), r.technique, 1.5, n);
  EXPECT_NEAR(f.flight_time, r.value, 1e-9);
  EXPECT_LE(r.value, 1.85);
  // one twist more: the kick model or the minimum flight rules it out for this technique
  const KickEstimate k = EstimateKick(HumanBody(), r.technique);
  if ((n + 1) * k.rotation / (2 * kPi) < 1.5) {
    try {
      EXPECT_GT(FindMinimumFlight(HumanBody(), r.technique, 1.5, n + 1).flight_time, 1.85);
    } catch (const DesignError&) {
    }
  }
}

// 3 twists with the human's arms land only from a narrow set of techniques that no global point
// hits (the preset's does not twist enough): the fixed-n search then finds one the way
// --maximise twists does, and optimises from it.
TEST(Optimise, AFixedTwistCountNoGlobalPointLandsIsFoundThroughTheKickModel) {
  OptimiseOptions o;
  o.objective = Objective::kMomentum;
  o.target = {1.5, 3, 1.85};
  o.free = {"right_shoulder_abduction", "left_shoulder_abduction"};
  const OptimiseResult r = Optimise(HumanBody(), HumanTechnique(), o, {0, {}});
  EXPECT_EQ(r.design.target.twists, 3);
  ExpectLands(r.design.dive, 1.5, 3);
  EXPECT_DOUBLE_EQ(r.value, r.design.l);
  bool first_design_stage_failed = true, used_min_flight = false;
  for (const OptimiseEvaluation& e : r.history) {
    if (e.stage == "min_flight") used_min_flight = true;
    if (e.stage == "design" && !used_min_flight && e.feasible) first_design_stage_failed = false;
  }
  EXPECT_TRUE(first_design_stage_failed);
  EXPECT_TRUE(used_min_flight);
}

// The failure shape of Yeadon's male1 with both arms in 3D (docs/optimise.md): every landing
// technique of the search fails to design at the flight time but a later one. The old last
// step tried 20 candidates and exited with the first failure ("did not converge"); the first
// candidate that designs must win, the same one for every thread count.
TEST(Optimise, TheFinalDesignFallsBackToTheNextLandingTechnique) {
  const Design real = DesignDive(OneArm(), OneArmTechnique(), {1.5, 2, 1.7});
  constexpr std::size_t kFailing = 25, kCandidates = 30;
  for (int threads : {1, 3}) {
    std::atomic<int> calls = 0;
    const detail::FirstDesignResult r = detail::FirstDesign(
        kCandidates,
        [&](std::size_t i) {
          ++calls;
          if (i < kFailing || i % 2 == 0)
            throw DesignError(DesignError::Kind::kNoConvergence, "candidate " + std::to_string(i));
          Design d = real;
          d.l = static_cast<double>(i);
          return d;
        },
        threads);
    ASSERT_TRUE(r.design.has_value()) << threads;
    EXPECT_EQ(r.index, 25u);
    EXPECT_EQ(r.design->l, 25.0);
    // batches of 8: candidates 0..31 exist only up to 29, so the fourth batch is 24..29
    EXPECT_EQ(r.tried, kCandidates);
    EXPECT_EQ(calls.load(), static_cast<int>(kCandidates));
    ASSERT_TRUE(r.first_error.has_value());
    EXPECT_STREQ(r.first_error->what(), "candidate 0");
  }
  // none designs: no design, the first candidate's error
  const detail::FirstDesignResult none = detail::FirstDesign(
      3,
      [](std::size_t i) -> Design {
        throw DesignError(DesignError::Kind::kNoConvergence, "candidate " + std::to_string(i));
      },
      2);
  EXPECT_FALSE(none.design.has_value());
  EXPECT_STREQ(none.first_error->what(), "candidate 0");
  // the first candidate designs: one batch only
  std::atomic<int> calls = 0;
  const detail::FirstDesignResult first = detail::FirstDesign(
      100,
      [&](std::size_t) {
        ++calls;
        return real;
      },
      2);
  EXPECT_EQ(first.index, 0u);
  EXPECT_EQ(calls.load(), static_cast<int>(detail::kDesignBatch));
  EXPECT_FALSE(first.first_error.has_value());
}

// The search with a small budget (16 global points, local runs of 20): the answer's step says
// its landing technique was designed at the flight time, and the dive written lands.
TEST(Optimise, TheMostTwistsAreDesignedAtTheFlightTimeWithASmallBudget) {
  OptimiseOptions o;
  o.objective = Objective::kTwists;
  o.target = {1.5, 0, 1.85};
  o.free = {"right_shoulder_abduction", "left_shoulder_abduction", "left_hip_abduction"};
  o.global_points = 16;
  o.local_evaluations = 20;
  const OptimiseResult a = Optimise(HumanBody(), HumanTechnique(), o, {1, {}});
  const OptimiseResult b = Optimise(HumanBody(), HumanTechnique(), o, {3, {}});
  ASSERT_FALSE(a.twists_steps.empty());
  EXPECT_TRUE(a.twists_steps.back().designed);
  EXPECT_EQ(a.twists_steps.back().twists, a.design.target.twists);
  ExpectLands(a.design.dive, 1.5, a.design.target.twists);
  EXPECT_EQ(a.design.l, b.design.l);
  EXPECT_EQ(a.value, b.value);
}

// Odd half twists (a code's 2.5 twists): the optimiser's techniques return with the start
// mirrored, which the designer refuses for them; the optimiser says so with the designer's
// numbers (how far from the axis the move back leaves L_B), for every objective, before any
// search.
TEST(Optimise, OddHalfTwistsAreRefusedWithTheDesignersNumbers) {
  for (Objective objective : {Objective::kTwists, Objective::kTilt}) {
    OptimiseOptions o;
    o.objective = objective;
    o.target = {1.5, 2, 1.85};
    o.target.plus_half_twist = true;
    o.free = {"right_shoulder_abduction"};
    std::string why;
    EXPECT_TRUE(o.IsValid(HumanBody(), HumanTechnique(), &why)) << why;
    int evaluations = 0;
    try {
      Optimise(HumanBody(), HumanTechnique(), o,
               {1, [&](std::size_t, std::size_t) { ++evaluations; }});
      FAIL() << "expected a refusal";
    } catch (const DesignError& e) {
      const std::string m = e.what();
      EXPECT_EQ(e.kind(), DesignError::Kind::kUnreachable) << m;
      EXPECT_NE(m.find("start action mirrored"), std::string::npos) << m;
      EXPECT_NE(m.find("5 half twists"), std::string::npos) << m;
      EXPECT_NE(m.find(" deg"), std::string::npos) << m;  // the miss, in the designer's words
    }
    EXPECT_EQ(evaluations, 0);
  }
}

TEST(Optimise, NoLandingTechniqueSaysWhy) {
  OptimiseOptions o = OneArmMomentum();
  o.objective = Objective::kTwists;
  o.target.flight_time = 0.3;
  o.global_points = 6;
  try {
    Optimise(OneArm(), OneArmTechnique(), o);
    FAIL() << "expected no dive";
  } catch (const DesignError& e) {
    EXPECT_EQ(e.kind(), DesignError::Kind::kFlightTooShort);
    EXPECT_NE(std::string(e.what()).find("in 0.3 s"), std::string::npos) << e.what();
  }
}

TEST(Optimise, BadOptionsAreRejectedWithTheReason) {
  auto reason = [](OptimiseOptions o) {
    std::string why;
    EXPECT_FALSE(o.IsValid(HumanBody(), HumanTechnique(), &why));
    return why;
  };
  OptimiseOptions o;
  o.objective = Objective::kTilt;
  o.target = {1.5, 2, 1.7};
  o.free = {"right_shoulder_abduction"};
  std::string why;
  EXPECT_TRUE(o.IsValid(HumanBody(), HumanTechnique(), &why)) << why;
  OptimiseOptions bad = o;
  bad.free = {"right_wing"};
  EXPECT_NE(reason(bad).find("no such coordinate"), std::string::npos);
  bad = o;
  bad.free = {};
  EXPECT_NE(reason(bad).find("at least one free"), std::string::npos);
  bad = o;
  bad.bounds = {{"left_hip_abduction", {-0.3, 0}}};
  EXPECT_NE(reason(bad).find("not a free coordinate"), std::string::npos);
  bad = o;
  bad.bounds = {{"right_shoulder_abduction", {1, 0}}};
  EXPECT_NE(reason(bad).find("LO <= HI"), std::string::npos);
  bad = o;
  bad.min_move_time = 0.6;
  EXPECT_NE(reason(bad).find("move times"), std::string::npos);
  bad = o;
  bad.objective = Objective::kEntryError;
  EXPECT_NE(reason(bad).find("timing error"), std::string::npos);
  bad = o;
  bad.target.twists = 0;
  EXPECT_NE(reason(bad).find("1..50 twists"), std::string::npos);
  EXPECT_THROW(Optimise(HumanBody(), HumanTechnique(), bad), DesignError);
}

TEST(Optimise, DefaultRangesGoByTheCoordinatesName) {
  const auto a = DefaultJointRange("left_shoulder_abduction");
  ASSERT_TRUE(a);
  EXPECT_DOUBLE_EQ(a->lo, -20 * kDeg);
  EXPECT_DOUBLE_EQ(a->hi, 180 * kDeg);
  EXPECT_TRUE(DefaultJointRange("right_arm_abduction"));
  EXPECT_FALSE(DefaultJointRange("neck_rotation"));
  for (const JointRangeInfo& r : DefaultJointRanges()) EXPECT_LT(r.lo_deg, r.hi_deg) << r.suffix;
  for (Objective o : {Objective::kTwists, Objective::kTilt, Objective::kMomentum,
                      Objective::kEffort, Objective::kEntryError})
    EXPECT_EQ(ObjectiveNamed(ObjectiveName(o)), o);
}

TEST(TimingErrors, PerturbedTimingsKeepTheFlightAndTheOrder) {
  const Timings nominal{0, 0.25, 0.85, 0.25, 0.35};
  for (std::uint64_t i = 0; i < 200; ++i) {
    const Timings t = PerturbedTimings(nominal, 0.05, 7, i);
    EXPECT_NEAR(t.flight_time(), nominal.flight_time(), 1e-12);
    for (double tau : {t.tau1, t.tau2, t.tau3, t.tau4, t.tau5}) EXPECT_GE(tau, 0);
    EXPECT_GE(t.tau2, 1e-3 - 1e-15);
  }
  // the same (seed, index) draws the same numbers; another seed others
  const Timings a = PerturbedTimings(nominal, 0.05, 7, 3),
                b = PerturbedTimings(nominal, 0.05, 7, 3);
  EXPECT_EQ(a.tau2, b.tau2);
  EXPECT_NE(PerturbedTimings(nominal, 0.05, 8, 3).tau2, a.tau2);
  // no error: the nominal timings exactly
  const Timings z = PerturbedTimings(nominal, 0, 7, 3);
  EXPECT_NEAR(z.tau3, nominal.tau3, 1e-15);
  EXPECT_EQ(z.tau2, nominal.tau2);
}

TEST(TimingErrors, EntryErrorsVanishWithoutErrorsAndGrowWithThem) {
  const Design d = DesignDive(OneArm(), OneArmTechnique(), {1.5, 2, 1.7});
  TimingErrorOptions o;
  o.samples = 16;
  o.sigma = 0;
  // the perturbed dive is the design itself: the same simulation, the same entry
  EXPECT_LT(SimulateTimingErrors(OneArm(), OneArmTechnique(), d, o).max, 1e-9);
  o.sigma = 0.005;
  const TimingErrorResult small = SimulateTimingErrors(OneArm(), OneArmTechnique(), d, o, {1, {}});
  o.sigma = 0.04;
  const TimingErrorResult large = SimulateTimingErrors(OneArm(), OneArmTechnique(), d, o, {1, {}});
  const TimingErrorResult large2 = SimulateTimingErrors(OneArm(), OneArmTechnique(), d, o, {3, {}});
  EXPECT_GT(small.mean, 0);
  EXPECT_GT(large.mean, 3 * small.mean);  // about linear in sigma for small errors (x8)
  EXPECT_LE(large.mean, large.rms);
  EXPECT_LE(large.rms, large.max);
  EXPECT_EQ(large.mean, large2.mean);  // thread count
  // one sample by hand: its somersault error is the perturbed dive's, simulated here again
  const TimingErrorSample& s = large.samples[5];
  Dive p = BuildDive(OneArm(), OneArmTechnique(), d.l, s.timings, "p");
  p.duration = 1.7;
  EXPECT_NEAR(Simulate(p).somersaults() - d.check.somersaults(), s.somersaults, 1e-12);
}

TEST(Optimise, TheRobustTechniqueHasASmallerEntryErrorThanThePresets) {
  OptimiseOptions o = OneArmMomentum();
  o.objective = Objective::kEntryError;
  o.robust_sigma = 0.02;
  o.robust_samples = 16;
  o.global_points = 12;
  o.local_starts = 1;
  o.local_evaluations = 30;
  const OptimiseResult r = Optimise(OneArm(), OneArmTechnique(), o);
  ASSERT_TRUE(r.timing_errors);
  EXPECT_DOUBLE_EQ(r.timing_errors->mean, r.value);
  ExpectLands(r.design.dive, 1.5, 2);
  const Design preset = DesignDive(OneArm(), OneArmTechnique(), o.target);
  TimingErrorOptions e;
  e.sigma = 0.02;
  e.samples = 16;
  EXPECT_LE(r.value, SimulateTimingErrors(OneArm(), OneArmTechnique(), preset, e).mean);
  EXPECT_EQ(r.parameters.back().name, "split");
}

}  // namespace
}  // namespace salto::design
