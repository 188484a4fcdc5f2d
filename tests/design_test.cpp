// The dive designer and the flight-time scan (include/salto/design/): designed dives land where
// they were asked to, impossible requests say why in numbers, the scan agrees with single
// designs, and the paper's master formula closes on the designed dives.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "salto/design/designer.hpp"
#include "salto/design/joint_ranges.hpp"
#include "salto/design/scan.hpp"
#include "salto/design/technique_search.hpp"
#include "salto/mass_properties.hpp"
#include "salto/presets/human.hpp"
#include "salto/presets/one_arm_diver.hpp"
#include "salto/simulate.hpp"
#include "support/test_dives.hpp"

namespace salto::design {
namespace {

constexpr double kPi = std::numbers::pi;

// The designer's contract: a designed dive, simulated with the default options, makes m
// somersaults and n twists to this many radians and ends this close to the somersault axis.
constexpr double kLanding = 1e-6;
// Scan rows and single designs come from the same shooting runs (rtol 1e-12) solved to 1e-10
// rad in the somersault; the momentum and timings they find agree to this relative size.
constexpr double kSameSolve = 1e-7;
// The geometric phase from sampled L_B (trapezoidal rule on 20001 samples: error ~2e-8 rad,
// falling as the square of the spacing) closes Cabrera's formula to this (rad).
constexpr double kSampledPhase = 1e-6;

using salto::testing::HumanBody;
using salto::testing::OneArm;

// The designer's message for a flight that is too short names the shortest one like this.
std::string NeedAtLeast(double seconds) {
  char text[64];
  std::snprintf(text, sizeof text, "need at least %.3f s of flight", seconds);
  return text;
}

double SomersaultInertia(const BodyModel& body, const Technique& t) {
  return EstimateKick(body, t).somersault_inertia;
}

// Simulates a designed dive the way `salto simulate` does and checks the landing.
void ExpectLands(const Design& d, double m, int n) {
  const SimulationResult r = Simulate(d.dive);
  EXPECT_NEAR(r.angles.somersault, 2 * kPi * m, kLanding);
  EXPECT_NEAR(std::abs(r.angles.twist), 2 * kPi * n, kLanding);
  EXPECT_LT(std::abs(r.angles.tilt), kLanding);
  EXPECT_LT(std::hypot(r.L_B.x(), r.L_B.z()) / r.L_B.norm(), kLanding);
  EXPECT_NEAR(r.time, d.target.flight_time, 1e-12);
  EXPECT_DOUBLE_EQ(d.dive.L0_B.y(), d.l);
  EXPECT_EQ(d.dive.L0_B.x(), 0);
  EXPECT_EQ(d.dive.L0_B.z(), 0);
}

TEST(Design, OneArmDiverLandsOneAndAHalfSomersaultsWithTwoTwists) {
  const Design d = DesignDive(OneArm(), OneArmTechnique(), {1.5, 2, 1.7});
  ExpectLands(d, 1.5, 2);
  EXPECT_NEAR(d.timings.flight_time(), 1.7, 1e-12);
  EXPECT_EQ(d.timings.tau1, 0);  // the default split: all pure somersault at the end
  EXPECT_EQ(d.timings.tau2, 0.25);
  EXPECT_EQ(d.timings.tau4, 0.25);  // the mirror return suffices: the body is front-back symmetric
  EXPECT_FALSE(d.return_adjusted);
  EXPECT_GT(d.timings.tau5, 0);
  // the kick model's corollary is a good starting guess (0.2 % here)
  EXPECT_NEAR(d.kick_l / d.l, 1, 0.01);
}

TEST(Design, ReproducesTheHandDesignedExample) {
  // examples/one_arm_1.5_somersaults_2_twists.yaml: l = 80, tau3 = 0.850741240 s,
  // tau5 = 0.355660959 s, tuned by hand to ~1e-9 s
  const Design d = DesignDive(OneArm(), OneArmTechnique(), {1.5, 2, 1.706402199});
  EXPECT_NEAR(d.l, 80, 1e-6);
  EXPECT_NEAR(d.timings.tau3, 0.850741240, 1e-8);
  EXPECT_NEAR(d.timings.tau5, 0.355660959, 1e-8);
}

TEST(Design, OneTwistAndNoTwistLand) {
  const Design one = DesignDive(OneArm(), OneArmTechnique(), {1.5, 1, 1.7});
  ExpectLands(one, 1.5, 1);
  const Design none = DesignDive(OneArm(), OneArmTechnique(), {1.5, 0, 1.7});
  ExpectLands(none, 1.5, 0);
  // no twist: a layout somersault, l T = 2 pi m I_yy, with no moves
  EXPECT_NEAR(none.l * 1.7, 3 * kPi * SomersaultInertia(OneArm(), OneArmTechnique()), 1e-12);
  EXPECT_EQ(none.dive.motion.Breakpoints(0, 1.7).size(), 0u);
  // the paper's observation: at the same flight time more twists need less momentum
  const Design two = DesignDive(OneArm(), OneArmTechnique(), {1.5, 2, 1.7});
  EXPECT_LT(two.l, one.l);
  EXPECT_LT(one.l, none.l);
}

TEST(Design, TheSplitOnlyMovesThePureSomersault) {
  DesignOptions o;
  o.split = 0.5;
  const Design a = DesignDive(OneArm(), OneArmTechnique(), {1.5, 1, 1.8}, o);
  const Design b = DesignDive(OneArm(), OneArmTechnique(), {1.5, 1, 1.8});
  ExpectLands(a, 1.5, 1);
  EXPECT_NEAR(a.timings.tau1, a.timings.tau5, 1e-15);
  EXPECT_NEAR(a.timings.tau1 + a.timings.tau5, b.timings.tau5, 1e-12);
  EXPECT_NEAR(a.l, b.l, kSameSolve * b.l);
  EXPECT_NEAR(a.timings.tau3, b.timings.tau3, kSameSolve);
}

TEST(Design, OtherMoveTimesAndProfilesLand) {
  Technique t = OneArmTechnique(0.4);
  t.profile = Profile::kQuintic;
  const Design d = DesignDive(OneArm(), t, {1.5, 2, 1.9});
  ExpectLands(d, 1.5, 2);
  EXPECT_EQ(d.timings.tau2, 0.4);
  EXPECT_EQ(d.timings.tau4, 0.4);
}

// The pure somersault of stages 1 and 5 turns about the middle principal axis, which is
// unstable: after the twist (tau5) it amplifies small errors by e^(lambda tau5), lambda = l
// sqrt((1/I_z - 1/I_y)(1/I_y - 1/I_x)) ~ 0.05 l. Before the twist (tau1) L_B sits exactly on
// the axis and nothing grows.
TEST(Design, PureSomersaultBeforeTheTwistKeepsTheLandingExact) {
  DesignOptions late, early;
  early.split = 1;
  const Design a = DesignDive(OneArm(), OneArmTechnique(), {2.5, 1, 1.9}, late);
  const Design b = DesignDive(OneArm(), OneArmTechnique(), {2.5, 1, 1.9}, early);
  ExpectLands(a, 2.5, 1);
  ExpectLands(b, 2.5, 1);
  EXPECT_EQ(b.timings.tau5, 0);
  EXPECT_GT(a.off_axis, 100 * b.off_axis);  // tau5 = 1.3 s at l = 127: e^8 ~ 3000
  EXPECT_LT(b.off_axis, 1e-9);
}

// The one-arm diver is exactly symmetric under x -> -x (docs/bodies.md), so one condition on
// tau3 puts L back on the axis: when L_x vanishes after stage 4, L_z does too.
TEST(Design, OneConditionSufficesForTheSymmetricBody) {
  DesignOptions o;
  o.return_timing = ReturnTiming::kMirror;
  const TwistCore c = SolveTwistCore(OneArm(), OneArmTechnique(), 2, 70, o);
  EXPECT_LT(c.off_axis, o.axis_tolerance);
  EXPECT_EQ(c.tau4, 0.25);
  EXPECT_FALSE(c.return_adjusted);
  EXPECT_NEAR(std::abs(c.twist), 4 * kPi, 1e-9);
}

// The human's feet point forward: no x -> -x symmetry, so the mirror return misses the axis and
// the designer lets tau4 adjust.
TEST(Design, TheHumanNeedsTheReturnTimingAdjusted) {
  DesignOptions mirror;
  mirror.return_timing = ReturnTiming::kMirror;
  try {
    SolveTwistCore(HumanBody(), HumanTechnique(), 2, 80, mirror);
    ADD_FAILURE() << "the mirror return cannot reach the axis on the human";
  } catch (const DesignError& e) {
    EXPECT_EQ(e.kind(), DesignError::Kind::kAsymmetric);
    EXPECT_NE(std::string(e.what()).find("rad off the somersault axis"), std::string::npos);
  }
  const Design d = DesignDive(HumanBody(), HumanTechnique(), {1.5, 2, 1.7});
  ExpectLands(d, 1.5, 2);
  EXPECT_TRUE(d.return_adjusted);
  EXPECT_NEAR(d.timings.tau4, 0.267, 0.005);  // the arm comes back up ~17 ms slower
}

TEST(Design, TooManyTwistsForTheFlightSayWhyInNumbers) {
  try {
    DesignDive(OneArm(), OneArmTechnique(), {1.5, 3, 1.7});
    ADD_FAILURE() << "3 twists do not fit in 1.7 s";
  } catch (const DesignError& e) {
    EXPECT_EQ(e.kind(), DesignError::Kind::kFlightTooShort);
    const MinimumFlight mf = FindMinimumFlight(OneArm(), OneArmTechnique(), 1.5, 3);
    EXPECT_EQ(mf.limit, MinimumFlight::Limit::kPureTwisting);
    const std::string what = e.what();
    EXPECT_NE(what.find(NeedAtLeast(mf.flight_time)), std::string::npos) << what;
    EXPECT_NE(what.find("the flight is 1.700 s"), std::string::npos) << what;
    // that shortest flight is the pure twisting somersault: tau1 = tau5 = 0 makes exactly m
    EXPECT_NEAR(mf.core.somersault, 3 * kPi, 1e-9);
    EXPECT_GT(mf.flight_time, 5);  // ~7.4 s: far beyond any real flight
  }
}

TEST(Design, SomersaultsBelowTheKickLimitAreUnreachable) {
  try {
    DesignDive(OneArm(), OneArmTechnique(), {1.5, 4, 1.7});
    ADD_FAILURE() << "4 twists come with more than 1.5 somersaults";
  } catch (const DesignError& e) {
    EXPECT_EQ(e.kind(), DesignError::Kind::kUnreachable);
    const std::string what = e.what();
    EXPECT_NE(what.find("with 4 twists this body makes at least 1.92"), std::string::npos) << what;
    EXPECT_NE(what.find("1.5 is not reachable"), std::string::npos) << what;
  }
}

TEST(Design, BadRequestsAreRejected) {
  auto kind_of = [](const BodyModel& body, const Technique& t, const Target& target) {
    try {
      DesignDive(body, t, target);
    } catch (const DesignError& e) {
      return e.kind();
    }
    return DesignError::Kind::kNoConvergence;  // stands for "no error"
  };
  using Kind = DesignError::Kind;
  EXPECT_EQ(kind_of(OneArm(), OneArmTechnique(), {0, 1, 1.7}), Kind::kBadRequest);
  EXPECT_EQ(kind_of(OneArm(), OneArmTechnique(), {1.5, -1, 1.7}), Kind::kBadRequest);
  EXPECT_EQ(kind_of(OneArm(), OneArmTechnique(), {1.5, 1, 0}), Kind::kBadRequest);
  EXPECT_EQ(kind_of(OneArm(), OneArmTechnique(), {1.5, 1, NAN}), Kind::kBadRequest);
  EXPECT_EQ(kind_of(OneArm(), OneArmTechnique(0), {1.5, 1, 1.7}), Kind::kBadRequest);
  Technique unknown{{{"left_arm_abduction", kPi, 0}}};
  EXPECT_EQ(kind_of(OneArm(), unknown, {1.5, 1, 1.7}), Kind::kBadRequest);
  Technique twice{{{"right_arm_abduction", kPi, 0}, {"right_arm_abduction", kPi, 0}}};
  EXPECT_EQ(kind_of(OneArm(), twice, {1.5, 1, 1.7}), Kind::kBadRequest);
  Technique still{{{"right_arm_abduction", kPi, kPi}}};
  EXPECT_EQ(kind_of(OneArm(), still, {1.5, 1, 1.7}), Kind::kBadRequest);
  // the human with the left arm down and the right one overhead: no steady somersault
  Technique lopsided{{{"right_shoulder_abduction", kPi, 0}}};
  EXPECT_EQ(kind_of(HumanBody(), lopsided, {1.5, 1, 1.7}), Kind::kNotSteady);
  DesignOptions o;
  o.split = 2;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_FALSE(why.empty());
}

// The kick model of the one-arm move against the paper's tilt lemma: the arm moves in the yz
// plane, so the kick is a rotation of L about x by chi = int I^-1_xx A_x d alpha.
TEST(Design, TheKickAgreesWithTheTiltLemma) {
  const KickEstimate k = EstimateKick(OneArm(), OneArmTechnique());
  Workspace ws(OneArm());
  const int steps = 2000;
  double chi = 0;
  for (int i = 0; i <= steps; ++i) {
    // alpha from pi down to 0 at unit rate: q' = -1 per unit alpha
    const double alpha = kPi * (1 - double(i) / steps), qdot = -kPi;
    const MassProperties mp = ComputeMassProperties(OneArm(), &alpha, &qdot, &ws);
    const double f = mp.I_Cm_B.inverse().row(0).dot(mp.A_B) / steps;  // per unit s
    chi += (i == 0 || i == steps) ? f / 2 : f;
  }
  EXPECT_NEAR(k.tilt, std::abs(chi), 1e-6);
  EXPECT_TRUE(k.twisting);
  EXPECT_GT(k.rotation, 0);
}

// In the limit of small l the moves become kicks, and the core's somersault per twist tends to
// the kick model's rotation per period (Montgomery: 2 E_t T_t / l - S).
TEST(Design, TheCoreTendsToTheKickModelAtSmallMomentum) {
  const KickEstimate k = EstimateKick(OneArm(), OneArmTechnique());
  const TwistCore small = SolveTwistCore(OneArm(), OneArmTechnique(), 1, 2);
  const TwistCore smaller = SolveTwistCore(OneArm(), OneArmTechnique(), 1, 1);
  // the moves add somersault in proportion to l: extrapolate to l = 0
  const double limit = 2 * smaller.somersault - small.somersault;
  EXPECT_NEAR(limit, k.rotation, 1e-3 * k.rotation);
  EXPECT_NEAR(small.twist_period * small.l, k.period, 1e-2 * k.period);
}

// The paper's final corollary with independently computed terms: energies from the simulated
// stages, S from the closed-form Euler top, and S_- from the L_B path itself (the solid angle
// of the whole closed path, relative to the equator, is n S - S_-). Solving the corollary for
// T_air and for l gives back the designer's numbers.
TEST(Design, TheMasterFormulaAgreesWithTheDesign) {
  for (int n : {1, 2}) {
    const Design d = DesignDive(OneArm(), OneArmTechnique(), {1.5, n, 1.7});
    SimulateOptions o;
    o.samples = 20001;
    const SimulationResult r = Simulate(d.dive, o);
    // geometric phase of the closed path: -int u_z d psi (psi the azimuth about z)
    double geometric = 0;
    for (size_t i = 0; i + 1 < r.samples.L_B.size(); ++i) {
      const Eigen::Vector3d a = r.samples.L_B[i].normalized(),
                            b = r.samples.L_B[i + 1].normalized();
      double dpsi = std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x());
      dpsi = std::remainder(dpsi, 2 * kPi);
      geometric -= 0.5 * (a.z() + b.z()) * dpsi;
    }
    // Cabrera: the somersault is the dynamic phase minus the geometric phase
    EXPECT_NEAR(r.dynamic_phase - geometric, 3 * kPi, kSampledPhase) << n;
    const double S_minus = n * d.terms.S - geometric;
    EXPECT_NEAR(S_minus, d.terms.S_minus, kSampledPhase) << n;
    EXPECT_GT(S_minus, 0);                 // a small triangle ...
    EXPECT_LT(S_minus, 0.05 * d.terms.S);  // ... next to the orbit's solid angle
    // the corollary, solved for T_air and for l
    const MasterFormulaTerms& f = d.terms;
    const Timings& t = d.timings;
    const double l = d.l;
    const double corrections = 2 * t.tau2 * (f.E2_mean - f.E_s) / l +
                               2 * t.tau4 * (f.E4_mean - f.E_s) / l +
                               2 * t.tau3 * (f.E_t - f.E_s) / l;
    const double lhs = 3 * kPi + n * f.S - S_minus;
    EXPECT_NEAR((lhs - corrections) * l / (2 * f.E_s), 1.7, kSampledPhase) << n;
    const double I_yy = SomersaultInertia(OneArm(), OneArmTechnique());
    EXPECT_NEAR(I_yy * (lhs - corrections) / 1.7, l, kSampledPhase * l) << n;
    // E_s and E_t as the closed forms give them
    EXPECT_NEAR(f.E_s, r.intervals.back().mean_energy, 1e-9 * f.E_s);
  }
}

TEST(Design, TheScanAgreesWithSingleDesigns) {
  ScanOptions o;
  o.l_min = 60;
  o.l_max = 100;
  o.l_step = 20;
  o.max_twists = 3;
  const ScanResult s = Scan(OneArm(), OneArmTechnique(), o);
  ASSERT_EQ(s.rows.size(), 12u);
  const double I_yy = SomersaultInertia(OneArm(), OneArmTechnique());
  for (const ScanRow& row : s.rows) {
    if (row.twists == 0) {
      EXPECT_NEAR(row.flight_time * row.l, 3 * kPi * I_yy, 1e-12 * row.l);
      continue;
    }
    ASSERT_TRUE(std::isfinite(row.flight_time)) << row.twists << " " << row.l;
    if (row.twists == 3) {
      EXPECT_FALSE(row.feasible);  // the core alone makes more than 1.5 somersaults
      EXPECT_LT(row.pure_somersault, 0);
      continue;
    }
    EXPECT_TRUE(row.feasible);
    EXPECT_NEAR(row.flight_time, row.pure_somersault + 0.25 + row.tau3 + row.tau4, 1e-12);
    const Design d = DesignDive(OneArm(), OneArmTechnique(), {1.5, row.twists, row.flight_time});
    EXPECT_NEAR(d.l, row.l, kSameSolve * row.l);
    EXPECT_NEAR(d.timings.tau3, row.tau3, kSameSolve);
    EXPECT_NEAR(d.timings.tau5, row.pure_somersault, kSameSolve);
  }
  // the curves fall with l, and more twists need less time at the same l
  for (size_t i = 0; i + 1 < s.rows.size(); ++i) {
    if (s.rows[i].twists == s.rows[i + 1].twists) {
      EXPECT_GT(s.rows[i].flight_time, s.rows[i + 1].flight_time);
    }
  }
  for (size_t i = 0; i + 3 < 9; ++i) EXPECT_GT(s.rows[i].flight_time, s.rows[i + 3].flight_time);
  // flights of 1.5 to 2 s: up to 2 twists; 3 twists need ~7.4 s
  EXPECT_EQ(s.max_feasible_twists, 2);
  ASSERT_EQ(s.limits.size(), 4u);
  EXPECT_TRUE(s.limits[2].fits_range);
  EXPECT_FALSE(s.limits[3].fits_range);
  EXPECT_GT(s.limits[3].min_flight_time, 2.0);
  EXPECT_NE(s.limits[3].reason.find("s of flight"), std::string::npos);
  // the momenta for the ends of the flight range are designs for those flights
  const Design at_max = DesignDive(OneArm(), OneArmTechnique(), {1.5, 2, 2.0});
  EXPECT_NEAR(s.limits[2].l_low, at_max.l, kSameSolve * at_max.l);
  // the end of the 2-twist curve: the pure twisting somersault
  EXPECT_EQ(s.limits[2].limit, MinimumFlight::Limit::kPureTwisting);
  const Design shortest =
      DesignDive(OneArm(), OneArmTechnique(), {1.5, 2, s.limits[2].min_flight_time + 1e-6});
  EXPECT_NEAR(shortest.l, s.limits[2].l_max, 1e-4 * shortest.l);
  EXPECT_LT(shortest.timings.tau5, 1e-5);
  EXPECT_NE(ScanCsv(s).find("twists,l,flight_time,pure_somersault,tau3,tau4,feasible\n0,60,"),
            std::string::npos);
}

// The twist a simulation did: its final twist angle less its initial one (0 forward; pi
// backward, where the angles' frame W' has x' = -x_W).
double TwistDone(const SimulationResult& r) {
  return r.angles.twist - r.intervals.front().angles_start.twist;
}

// A backward design lands like a forward one: m somersaults about l_W (positive in the
// convention of orientation.hpp, which measures them about l_W = -l y_W), n twists done, on the
// axis with L_B = (0, -l, 0), the body turning head backward.
void ExpectLandsBackward(const Design& d, double m, int n) {
  SimulateOptions o;
  o.samples = 101;
  const SimulationResult r = Simulate(d.dive, o);
  EXPECT_NEAR(r.angles.somersault, 2 * kPi * m, kLanding);
  EXPECT_NEAR(std::abs(TwistDone(r)), 2 * kPi * n, kLanding);
  EXPECT_LT(std::abs(r.angles.tilt), kLanding);
  EXPECT_LT(std::hypot(r.L_B.x(), r.L_B.z()) / r.L_B.norm(), kLanding);
  EXPECT_LT(r.L_B.y(), 0);
  EXPECT_NEAR(r.time, d.target.flight_time, 1e-12);
  EXPECT_DOUBLE_EQ(d.dive.L0_B.y(), -d.l);
  EXPECT_EQ(d.dive.L0_B.x(), 0);
  EXPECT_EQ(d.dive.L0_B.z(), 0);
  // a backward somersault: the head (body z) moves towards -x_W in the first sample step
  const Eigen::Vector3d head = r.samples.q_WB[1] * Eigen::Vector3d::UnitZ();
  EXPECT_LT(head.x(), 0);
}

// The equations are reversible: L_B(t) -> -L_B(T - t) with the shape path run backwards. A
// forward dive run backwards is a backward dive whose moves come in the order of the stages
// reversed (the move back becomes the first move). With tau4 = tau2 (the one-arm diver) that is
// the forward dive with tau1 and tau5 swapped, and only their sum changes the end state: the
// backward design has the forward one's momentum and timings.
TEST(Design, BackwardDivesAreForwardDivesRunBackwards) {
  for (int n : {0, 1, 2}) {
    Target back{1.5, n, 1.7};
    back.direction = SomersaultDirection::kBackward;
    const Design f = DesignDive(OneArm(), OneArmTechnique(), {1.5, n, 1.7});
    const Design b = DesignDive(OneArm(), OneArmTechnique(), back);
    ExpectLandsBackward(b, 1.5, n);
    EXPECT_NEAR(b.l, f.l, kSameSolve * f.l) << n;
    EXPECT_NEAR(b.timings.tau3, f.timings.tau3, kSameSolve) << n;
    EXPECT_NEAR(b.timings.tau5, f.timings.tau5, kSameSolve) << n;
    EXPECT_LT(std::abs(b.twist_error), kLanding) << n;
  }
  // the human's feet break the front-back symmetry (tau4 != tau2): the forward dive run
  // backwards starts with the move of duration tau4 ...
  const Design f = DesignDive(HumanBody(), HumanTechnique(), {1.5, 2, 1.7});
  const Timings& t = f.timings;
  Technique reversed = HumanTechnique(t.tau4);
  const Dive run_back =
      BuildDive(HumanBody(), reversed, f.l, {t.tau5, t.tau4, t.tau3, t.tau2, t.tau1}, "reversed",
                SomersaultDirection::kBackward);
  const SimulationResult r = Simulate(run_back);
  EXPECT_NEAR(r.angles.somersault, 3 * kPi, kLanding);
  EXPECT_NEAR(std::abs(TwistDone(r)), 4 * kPi, kLanding);
  EXPECT_LT(std::hypot(r.L_B.x(), r.L_B.z()) / r.L_B.norm(), kLanding);
  // ... while the designer keeps the first move at the technique's 0.25 s and solves tau4
  Target back{1.5, 2, 1.7};
  back.direction = SomersaultDirection::kBackward;
  const Design b = DesignDive(HumanBody(), HumanTechnique(), back);
  ExpectLandsBackward(b, 1.5, 2);
  EXPECT_EQ(b.timings.tau2, 0.25);
  EXPECT_TRUE(b.return_adjusted);
  EXPECT_LT(b.timings.tau4, 0.25);  // the arm comes back up faster than it went down
}

// The momentum l (kg m^2/s) and the nearest approach to the axis (rad) that a refusal of odd
// half twists reports ("At l = L kg m^2/s, ... at best A deg ..."); false if it does not.
bool ReportedApproach(const std::string& what, double* l, double* reported) {
  const size_t at_l = what.find("At l = "), at_best = what.find("at best ");
  if (at_l == std::string::npos || at_best == std::string::npos) return false;
  *l = std::stod(what.substr(at_l + 7));
  *reported = std::stod(what.substr(at_best + 8)) * kPi / 180;
  return true;
}

// After an odd number of half twists the body faces the other way, and the move back (stage 2
// reversed) turns L_B further from the axis instead of onto it: with L_B = (0, -l, 0) the
// whole-twist condition becomes a half-twist one, and no tau3 meets it. A scan over two twist
// periods: the whole twists come to the axis (within the grid's resolution), the odd half
// twists stay farther from it than the move's own tilt.
TEST(Design, OddHalfTwistsCannotStopOnTheAxis) {
  Target target{1.5, 1, 1.7};
  target.plus_half_twist = true;  // 1.5 twists, as in 5233D or 43/
  EXPECT_EQ(target.half_twists(), 3);
  std::string what;
  try {
    DesignDive(OneArm(), OneArmTechnique(), target);
    ADD_FAILURE() << "1.5 twists cannot stop on the axis";
  } catch (const DesignError& e) {
    EXPECT_EQ(e.kind(), DesignError::Kind::kUnreachable);
    what = e.what();
  }
  EXPECT_NE(what.find("3 half twists (1.5 twists) cannot end on the somersault axis"),
            std::string::npos)
      << what;
  // the momentum and the nearest approach it reports, checked by an independent scan
  double l = 0, reported = 0;
  ASSERT_TRUE(ReportedApproach(what, &l, &reported)) << what;
  const KickEstimate k = EstimateKick(OneArm(), OneArmTechnique());
  const double T_t = k.period / l;
  double nearest_whole = INFINITY, nearest_half = INFINITY;
  constexpr int kGrid = 800;
  for (int i = 0; i <= kGrid; ++i) {
    Timings tm;
    tm.tau2 = tm.tau4 = 0.25;
    tm.tau3 = 2 * T_t * i / kGrid;
    const SimulationResult r = Simulate(BuildDive(OneArm(), OneArmTechnique(), l, tm, "scan"));
    const Eigen::Vector3d u = r.L_B.normalized();
    nearest_whole = std::min(nearest_whole, std::acos(std::clamp(u.y(), -1.0, 1.0)));
    nearest_half = std::min(nearest_half, std::acos(std::clamp(-u.y(), -1.0, 1.0)));
  }
  EXPECT_LT(nearest_whole, 0.01);         // 0.6 deg: the grid steps 2.5 ms, L_B moves ~3 deg per ms
  EXPECT_GT(nearest_half, 1.3 * k.tilt);  // 9.4 deg against a tilt of 6.2 deg
  EXPECT_NEAR(reported, nearest_half, 0.003) << what;  // the designer's search, to 0.2 deg
  // one half twist, backward (5221D: back somersault with a half twist): the same
  target = {1, 0, 1.5};
  target.plus_half_twist = true;
  target.direction = SomersaultDirection::kBackward;
  try {
    DesignDive(OneArm(), OneArmTechnique(), target);
    ADD_FAILURE() << "half a twist cannot stop on the axis";
  } catch (const DesignError& e) {
    EXPECT_EQ(e.kind(), DesignError::Kind::kUnreachable);
    EXPECT_NE(std::string(e.what()).find("1 half twist (0.5 twists)"), std::string::npos)
        << e.what();
  }
}

// A stop action of its own (the arm back up over 0.4 s, quintic: not the mirror) does not stop
// 1.5 twists on the axis either: the designer refuses with kUnreachable and the nearest
// approach (exit 2 from the command line, not "did not converge"). Checked by an independent
// scan of tau3 with the stop at its own length: the reported angle is that scan's minimum, and
// it exceeds the start's tilt (the stop turns L_B back by about the start's rotation reversed,
// which at an odd half twist adds to the tilt instead of undoing it, docs/design.md).
TEST(Design, AnOwnStopActionRefusesOddHalfTwistsWithTheNearestApproach) {
  Technique t = OneArmTechnique();
  t.stop = {{"right_arm_abduction", kPi, 0, 0.4, Profile::kQuintic}};
  Target target{1.5, 1, 1.7};
  target.plus_half_twist = true;
  std::string what;
  try {
    DesignDive(OneArm(), t, target);
    ADD_FAILURE() << "1.5 twists with the arm's own stop";
  } catch (const DesignError& e) {
    EXPECT_EQ(e.kind(), DesignError::Kind::kUnreachable);
    what = e.what();
  }
  EXPECT_NE(what.find("3 half twists (1.5 twists) do not end on the somersault axis with this "
                      "technique's own stop action"),
            std::string::npos)
      << what;
  double l = 0, reported = 0;
  ASSERT_TRUE(ReportedApproach(what, &l, &reported)) << what;
  const KickEstimate k = EstimateKick(OneArm(), t);
  const double T_t = k.period / l;
  double nearest_half = INFINITY;
  constexpr int kGrid = 400;
  for (int i = 0; i <= kGrid; ++i) {
    Timings tm;
    tm.tau2 = 0.25;
    tm.tau4 = 0.4;
    tm.tau3 = 2 * T_t * i / kGrid;
    const SimulationResult r = Simulate(BuildDive(OneArm(), t, l, tm, "scan"));
    nearest_half =
        std::min(nearest_half, std::acos(std::clamp(-r.L_B.normalized().y(), -1.0, 1.0)));
  }
  EXPECT_GT(reported, k.tilt) << what;  // 7.0 deg against a tilt of 6.2 deg
  // the grid steps 5 ms, where L_B moves ~3 deg per ms near the axis: 0.5 deg
  EXPECT_NEAR(reported, nearest_half, 0.01) << what;
  EXPECT_LE(reported, nearest_half + 1e-4) << what;  // the designer's search refines the grid
}

// A scan of backward somersaults every half twist, in a piked shape: each whole-twist row is a
// backward design for its flight (the same solve), the odd half twists with the mirrored stop
// are infeasible rows whose limit is the designer's refusal, and the piked curve of 0 twists is
// the pure somersault with the pike's I_yy (not the layout's).
TEST(Design, TheScanDrawsBackwardPikedHalfTwistRows) {
  const Technique piked = HumanTechniqueIn(BodyPosition::kPike);
  ScanOptions o;
  o.somersaults = 2.5;
  o.l_min = o.l_max = 100;
  o.max_twists = 1;
  o.half_twists = true;
  o.direction = SomersaultDirection::kBackward;
  const ScanResult s = Scan(HumanBody(), piked, o);
  ASSERT_EQ(s.rows.size(), 3u);
  ASSERT_EQ(s.limits.size(), 3u);
  const double I_pike = SomersaultInertia(HumanBody(), piked);
  EXPECT_LT(I_pike, 0.8 * SomersaultInertia(HumanBody(), HumanTechnique()));
  EXPECT_NEAR(s.rows[0].flight_time * 100, 5 * kPi * I_pike, 1e-12 * 100);
  // half a twist: no core is solved; the limit carries the designer's refusal in degrees
  EXPECT_EQ(s.rows[1].half_twists, 1);
  EXPECT_FALSE(s.rows[1].feasible);
  EXPECT_TRUE(std::isnan(s.rows[1].flight_time));
  EXPECT_FALSE(s.limits[1].fits_range);
  EXPECT_NE(s.limits[1].reason.find("1 half twist (0.5 twists) cannot end on the somersault axis"),
            std::string::npos)
      << s.limits[1].reason;
  // one twist backward: the row is the design of its flight
  const ScanRow& one = s.rows[2];
  EXPECT_EQ(one.half_twists, 2);
  ASSERT_TRUE(one.feasible);
  const Design d = DesignDive(HumanBody(), piked,
                              {2.5, 1, one.flight_time, false, SomersaultDirection::kBackward});
  EXPECT_NEAR(d.l, one.l, kSameSolve * one.l);
  EXPECT_NEAR(d.timings.tau3, one.tau3, kSameSolve);
  EXPECT_LT(d.dive.L0_B.y(), 0);  // backward
  // an independent check: the design's dive simulated makes 2.5 backward somersaults, 1 twist
  const SimulationResult r = Simulate(d.dive);
  EXPECT_NEAR(r.angles.somersault, 5 * kPi, kLanding);
  EXPECT_NEAR(std::abs(r.angles.twist - r.intervals.front().angles_start.twist), 2 * kPi, kLanding);
  EXPECT_EQ(s.max_feasible_half_twists, 2);
  EXPECT_EQ(s.max_feasible_twists, 1);
  EXPECT_NE(ScanCsv(s).find("\n0.5,100,nan,nan,nan,nan,0\n1,100,"), std::string::npos)
      << ScanCsv(s);
}

// The ranges of motion: the table's ends are inside (the presets' techniques reach them: arms
// overhead at 180 deg, the tuck's hips at 120), a degree past an end is outside with both
// numbers in the message, and the designer and the scan refuse it only when asked to.
TEST(Design, TechniquesOutsideTheRangesOfMotionAreRefusedWhenAsked) {
  EXPECT_EQ(OutsideRangesOfMotion(HumanTechniqueIn(BodyPosition::kTuck)), "");
  EXPECT_EQ(OutsideRangesOfMotion(OneArmTechnique()), "");
  const RangeOfMotion* arm = RangeOfMotionOf("right_shoulder_abduction");
  ASSERT_NE(arm, nullptr);
  EXPECT_EQ(arm->lo_deg, -20);
  EXPECT_EQ(arm->hi_deg, 180);
  EXPECT_EQ(RangeOfMotionOf("CA1abduction"), nullptr);  // a Yeadon coordinate: no default
  Technique t = HumanTechnique();
  t.changes[0].to = -21 * kPi / 180;
  EXPECT_NE(OutsideRangesOfMotion(t).find("right_shoulder_abduction -21 deg (the twisting "
                                          "shape) is outside the range of motion [-20, 180] deg"),
            std::string::npos)
      << OutsideRangesOfMotion(t);
  Technique knee = HumanTechnique();
  knee.stop = {{"right_shoulder_abduction", kPi, 0, 0.25}, {"left_knee_flexion", -0.1, 0, 0.1}};
  EXPECT_NE(OutsideRangesOfMotion(knee).find("left_knee_flexion -5.73 deg (a move of the stop "
                                             "action) is outside the range of motion [0, 135]"),
            std::string::npos)
      << OutsideRangesOfMotion(knee);
  DesignOptions o;
  o.within_ranges = true;
  try {
    DesignDive(HumanBody(), t, {1.5, 1, 1.7}, o);
    ADD_FAILURE() << "-21 deg of abduction is outside the range";
  } catch (const DesignError& e) {
    EXPECT_EQ(e.kind(), DesignError::Kind::kBadRequest);
    EXPECT_NE(std::string(e.what()).find("the technique leaves a joint range: "),
              std::string::npos);
  }
  ScanOptions so;
  so.design = o;
  so.l_min = so.l_max = 80;
  EXPECT_THROW(Scan(HumanBody(), t, so), DesignError);
  // without the check the technique is designed: the range is the only objection
  const Design d = DesignDive(HumanBody(), t, {1.5, 1, 1.7});
  ExpectLands(d, 1.5, 1);
}

// The search's list and order: three techniques for the human in a layout or a pike, the
// preset's alone for a tuck and for the one-arm diver; every one inside the ranges of motion.
// The search takes the first that lands, stops at a bad request, and when none lands throws
// the first one's error with the others' reasons.
TEST(Design, TheSearchTriesTheBodysTechniquesInOrder) {
  const auto straight = CandidateTechniques(HumanBody(), BodyPosition::kStraight);
  ASSERT_EQ(straight.size(), 3u);
  EXPECT_EQ(CandidateTechniques(HumanBody(), BodyPosition::kPike).size(), 3u);
  EXPECT_EQ(CandidateTechniques(HumanBody(), BodyPosition::kTuck).size(), 1u);
  EXPECT_EQ(CandidateTechniques(OneArm(), BodyPosition::kStraight).size(), 1u);
  for (const BodyPosition p : {BodyPosition::kStraight, BodyPosition::kPike})
    for (const TechniqueCandidate& c : CandidateTechniques(HumanBody(), p)) {
      EXPECT_TRUE(c.technique.IsValid(HumanBody(), nullptr)) << c.name;
      EXPECT_EQ(OutsideRangesOfMotion(c.technique), "") << c.name;
    }
  // 3 twists in 1.7 s: the preset's arm needs 15.5 s, the T arms with the right one across land
  const Target three{1.5, 3, 1.7};
  const SearchResult found = SearchTechniques(
      straight, [&](const Technique& t) { return DesignDive(HumanBody(), t, three); });
  EXPECT_EQ(found.chosen, 1);
  ASSERT_EQ(found.refused.size(), 1u);
  EXPECT_NE(found.refused[0].find(NeedAtLeast(15.542)), std::string::npos) << found.refused[0];
  ExpectLands(*found.design, 1.5, 3);
  // the same technique designed on its own is the same dive
  const Design alone = DesignDive(HumanBody(), straight[1].technique, three);
  EXPECT_EQ(alone.l, found.design->l);
  // a bad request ends the search at once; no landing throws the first error with the others'
  int calls = 0;
  EXPECT_THROW(SearchTechniques(straight,
                                [&](const Technique&) -> Design {
                                  ++calls;
                                  throw DesignError(DesignError::Kind::kBadRequest, "bad");
                                }),
               DesignError);
  EXPECT_EQ(calls, 1);
  try {
    SearchTechniques(straight, [&](const Technique& t) -> Design {
      throw DesignError(DesignError::Kind::kFlightTooShort,
                        &t == &straight[0].technique ? "first" : "later");
    });
    ADD_FAILURE() << "nothing lands";
  } catch (const DesignError& e) {
    EXPECT_EQ(e.kind(), DesignError::Kind::kFlightTooShort);
    EXPECT_EQ(std::string(e.what()),
              "first; other techniques: arms from a T, the right one across the hips: no such "
              "dive: later; arms from a T, the right one across the hips, the left leg "
              "crossed: no such dive: later");
  }
}

TEST(Design, ScanOptionsAreChecked) {
  ScanOptions o;
  o.l_step = 0;
  EXPECT_FALSE(o.IsValid(nullptr));
  EXPECT_THROW(Scan(OneArm(), OneArmTechnique(), o), DesignError);
  o = ScanOptions();
  o.l_max = 10;
  EXPECT_FALSE(o.IsValid(nullptr));
  o = ScanOptions();
  o.flight_min = 3;
  EXPECT_FALSE(o.IsValid(nullptr));
}

}  // namespace
}  // namespace salto::design

namespace salto::design {
namespace {

// The return timings' name table: every name gives its timing back, the default comes first.
TEST(Design, ReturnTimingsRoundTripTheirNames) {
  for (const ReturnTimingInfo& r : ReturnTimings()) {
    EXPECT_EQ(ReturnTimingNamed(r.name), r.timing);
    EXPECT_STREQ(ReturnTimingName(r.timing), r.name);
  }
  EXPECT_EQ(ReturnTimings().size(), 3u);
  EXPECT_EQ(ReturnTimings().front().timing, DesignOptions{}.return_timing);
  EXPECT_EQ(ReturnTimingNamed("mirrored"), std::nullopt);
}

}  // namespace
}  // namespace salto::design
