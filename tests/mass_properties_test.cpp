#include "salto/mass_properties.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <functional>
// GCC 12 reports odeint's stepper copy as maybe-uninitialized (as in src/simulate.cpp)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/numeric/odeint.hpp>

#include "detail/dynamics_engine.hpp"
#include "salto/dynamics.hpp"
#include "salto/io/dive_file.hpp"
#include "salto/simulate.hpp"
#include "support/test_dives.hpp"

namespace salto {
namespace {

// Five-point central differences with step h: truncation h^4 f^(5) / 30 and rounding ~eps/h.
// Segment rates here reach ~50 rad/s, so h = 1e-4 keeps both below ~1e-11 relative.
constexpr double kFdStep = 1e-4;
// Theorem 2 against brute force: the issue asks for 1e-10 relative to |L|.
constexpr double kMomentumTolerance = 1e-10;
// The simulated space-fixed momentum q L_B q* drifts from l_W(0) by the integration error; at
// rtol = 1e-12 over these ~100-step flights that stays below 1e-10 relative.
constexpr double kSimulationRtol = 1e-12;

struct Pose {
  Eigen::Matrix3d R;   // segment orientation
  Eigen::Vector3d cm;  // segment centre of mass
};

// Segment poses in B straight from the joint definitions, recursively through the parents:
// written separately from ComputeSegmentKinematics so that the check is independent of it.
Pose PoseOf(const BodyModel& model, const Eigen::VectorXd& q, int i, Eigen::Vector3d* origin) {
  const Segment& s = model.segment(i);
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  if (s.parent >= 0) {
    Eigen::Vector3d po;
    const Pose p = PoseOf(model, q, s.parent, &po);
    o = po + p.R * s.p_PoSo_P;
    R = p.R * s.R_PJ0;
    for (size_t k = 0; k < s.axes.size(); ++k)
      R = R * Eigen::AngleAxisd(q[s.first_coordinate + k], s.axes[k]).toRotationMatrix();
  }
  *origin = o;
  return {R, o + R * s.p_SoScm_S};
}

// Total angular momentum about the CoM in space, summed segment by segment from each
// segment's own velocity, obtained by differentiating world poses in time.
Eigen::Vector3d BruteForceMomentum(const Dive& dive, double t, const Eigen::Matrix3d& R_WB,
                                   const Eigen::Vector3d& Omega_B) {
  const BodyModel& model = dive.body;
  const int n = model.num_segments();
  // world poses at t + h: body frame turning at the constant rate Omega_B, shape from the motion
  auto world = [&](double h, std::vector<Eigen::Matrix3d>* R, std::vector<Eigen::Vector3d>* p) {
    Eigen::VectorXd q(model.num_coordinates()), qdot(model.num_coordinates());
    dive.motion.Evaluate(t + h, q.data(), qdot.data());
    const Eigen::Matrix3d R_WBh =
        R_WB * (Omega_B.norm() > 0
                    ? Eigen::AngleAxisd(h * Omega_B.norm(), Omega_B.normalized()).toRotationMatrix()
                    : Eigen::Matrix3d::Identity());
    std::vector<Pose> poses(n);
    Eigen::Vector3d c = Eigen::Vector3d::Zero(), origin;
    for (int i = 0; i < n; ++i) {
      poses[i] = PoseOf(model, q, i, &origin);
      c += model.segment(i).mass * poses[i].cm / model.total_mass();
    }
    R->resize(n);
    p->resize(n);
    for (int i = 0; i < n; ++i) {
      (*R)[i] = R_WBh * poses[i].R;
      (*p)[i] = R_WBh * (poses[i].cm - c);
    }
  };
  std::vector<Eigen::Matrix3d> R0, Rm2, Rm1, Rp1, Rp2;
  std::vector<Eigen::Vector3d> p0, pm2, pm1, pp1, pp2;
  const double h = kFdStep;
  world(0, &R0, &p0);
  world(-2 * h, &Rm2, &pm2);
  world(-h, &Rm1, &pm1);
  world(h, &Rp1, &pp1);
  world(2 * h, &Rp2, &pp2);
  Eigen::Vector3d l = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d v = (pm2[i] - 8 * pm1[i] + 8 * pp1[i] - pp2[i]) / (12 * h);
    const Eigen::Matrix3d Rdot = (Rm2[i] - 8 * Rm1[i] + 8 * Rp1[i] - Rp2[i]) / (12 * h);
    const Eigen::Matrix3d W = Rdot * R0[i].transpose();  // skew: [omega_W]x
    const Eigen::Vector3d w(0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)),
                            0.5 * (W(1, 0) - W(0, 1)));
    const Segment& s = model.segment(i);
    l += s.mass * p0[i].cross(v) + R0[i] * s.I_Scm_S * R0[i].transpose() * w;
  }
  return l;
}

TEST(MassProperties, TheoremTwoMatchesMomentumSummedInSpace) {
  std::mt19937_64 rng(20261212);
  for (int trial = 0; trial < 12; ++trial) {
    testing::RandomDiveOptions o;
    o.segments = 2 + trial % 8;
    o.allow_linear = trial % 2 == 1;
    const Dive dive = testing::RandomDive(rng, o);
    SimulateOptions so;
    so.samples = 7 + trial;
    so.rtol = kSimulationRtol;
    const SimulationResult r = Simulate(dive, so);
    Workspace ws(dive.body);
    std::vector<double> corners = dive.motion.Breakpoints(-1, 2 * dive.duration);
    corners.push_back(0);
    corners.push_back(dive.duration);
    for (size_t k = 0; k < r.samples.t.size(); ++k) {
      const double t = r.samples.t[k];
      // the difference stencil needs a smooth motion over [t - 2h, t + 2h]
      if (std::any_of(corners.begin(), corners.end(),
                      [&](double c) { return std::abs(c - t) < 3 * kFdStep; }))
        continue;
      dive.motion.Evaluate(t, ws.q.data(), ws.qdot.data());
      const MassProperties mp = ComputeMassProperties(dive.body, ws.q.data(), ws.qdot.data(), &ws);
      const Eigen::Vector3d Omega = AngularVelocity(mp, r.samples.L_B[k]);
      const Eigen::Matrix3d R_WB = r.samples.q_WB[k].toRotationMatrix();
      const Eigen::Vector3d l_sim = R_WB * r.samples.L_B[k];
      const Eigen::Vector3d l_brute = BruteForceMomentum(dive, t, R_WB, Omega);
      EXPECT_LT((l_brute - l_sim).norm(), kMomentumTolerance * o.momentum)
          << "trial " << trial << " t " << t << "\n"
          << l_brute.transpose() << "\n"
          << l_sim.transpose();
      // and the space-fixed momentum is the take-off momentum
      EXPECT_LT((l_sim - dive.L0_B).norm(), kMomentumTolerance * o.momentum);
    }
  }
}

TEST(MassProperties, RigidShapeHasNoMomentumShiftAndCentredSegments) {
  std::mt19937_64 rng(5);
  const Dive dive = testing::RandomDive(rng, {});
  Workspace ws(dive.body);
  dive.motion.Evaluate(0.3, ws.q.data(), ws.qdot.data());
  ws.qdot.setZero();
  const MassProperties mp = ComputeMassProperties(dive.body, ws.q.data(), ws.qdot.data(), &ws);
  EXPECT_EQ(mp.A_B, Eigen::Vector3d::Zero());
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < dive.body.num_segments(); ++i)
    sum += dive.body.segment(i).mass * (ws.p_BoScm_B[i] - mp.p_BoCm_B);
  EXPECT_LT(sum.norm(), 1e-12 * dive.body.total_mass());  // the paper's sum m_i C_i = 0
  EXPECT_LT((mp.I_Cm_B - mp.I_Cm_B.transpose()).norm(), 1e-13 * mp.I_Cm_B.norm());
}

// Two formulations of Theorem 2: sums about a reference point shifted once (MassSums, the hot
// path, which sums fixed segments once per interval) and the direct sum about the CoM. They
// differ only by rounding: 1e-13 relative for these bodies of size ~1 m.
constexpr double kFormulationTolerance = 1e-13;

TEST(MassProperties, SumsAboutAPointEqualTheDirectTheoremTwo) {
  std::mt19937_64 rng(77);
  for (int trial = 0; trial < 20; ++trial) {
    testing::RandomDiveOptions o;
    o.segments = 2 + trial % 9;
    const Dive dive = testing::RandomDive(rng, o);
    Workspace ws(dive.body);
    dive.motion.Evaluate(0.37 * dive.duration, ws.q.data(), ws.qdot.data());
    ComputeSegmentKinematics(dive.body, ws.q.data(), ws.qdot.data(), &ws);
    const MassProperties direct = SumMassProperties(dive.body, ws);
    MassSums fixed, moving;
    fixed.p_BoP_B = moving.p_BoP_B = Eigen::Vector3d(0.3, -0.2, 0.5);  // any point will do
    for (int i = 0; i < dive.body.num_segments(); ++i)
      (i % 2 ? fixed : moving).Add(dive.body, ws, i);
    moving.Add(fixed);
    const MassProperties shifted = moving.Finish();
    EXPECT_NEAR(shifted.mass, direct.mass, 1e-13 * direct.mass);
    EXPECT_LT((shifted.p_BoCm_B - direct.p_BoCm_B).norm(), kFormulationTolerance);
    EXPECT_LT((shifted.I_Cm_B - direct.I_Cm_B).norm(),
              kFormulationTolerance * direct.I_Cm_B.norm());
    EXPECT_LT((shifted.A_B - direct.A_B).norm(), kFormulationTolerance * (1 + direct.A_B.norm()));
  }
}

// The right-hand side sums the fixed part of the body once per interval and carries each
// driven segment with the segments welded below it as one body: its Omega must be the one of
// the full computation at every time of every interval.
// Returns how many intervals took the general path (posed composites) and the common angle
// (swung limbs fitted on one angle).
struct FastPaths {
  int composite = 0, common = 0;
};
FastPaths ExpectFastOmegaEqualsTheFullComputation(const Dive& dive) {
  FastPaths used;
  detail::DynamicsEngine rhs(dive.body, dive.motion, 1.0);
  Workspace ws(dive.body);
  // the intervals as the simulation sets them: between breakpoints and knots, in order
  std::vector<double> b = dive.motion.Breakpoints(0, dive.duration),
                      knots = dive.motion.Knots(0, dive.duration);
  b.insert(b.end(), knots.begin(), knots.end());
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end()), b.end());  // the tables' ends are both
  b.insert(b.begin(), 0.0);
  b.push_back(dive.duration);
  const Eigen::Vector3d L(3, -20, 7);
  DiveState x{L.x(), L.y(), L.z(), 1, 0, 0, 0, 0};
  for (size_t k = 0; k + 1 < b.size(); ++k) {
    rhs.SetInterval(b[k], b[k + 1]);
    used.composite += rhs.num_composites() > 0;
    used.common += rhs.common_angle();
    // the paths exclude each other
    if (!rhs.interval_is_rigid()) {
      EXPECT_NE(rhs.num_composites() > 0, rhs.common_angle());
    }
    EXPECT_EQ(rhs.num_swung_bodies() > 0, rhs.common_angle());
    for (double f : {0.0, 0.3, 0.7, 1.0}) {
      const double t = b[k] + f * (b[k + 1] - b[k]);
      dive.motion.Evaluate(t, ws.q.data(), ws.qdot.data(),
                           f == 1.0 ? Motion::Side::kLeft : Motion::Side::kRight);
      const Eigen::Vector3d full =
          AngularVelocity(ComputeMassProperties(dive.body, ws.q.data(), ws.qdot.data(), &ws), L);
      EXPECT_LT((rhs.Omega(x, t) - full).norm(), kFormulationTolerance * 10 * full.norm()) << t;
    }
  }
  return used;
}

TEST(MassProperties, FastRightHandSideEqualsTheFullComputationOnRandomTrees) {
  std::mt19937_64 rng(78);
  testing::RandomDiveOptions o;
  o.segments = 8;
  o.allow_linear = true;
  FastPaths used;
  for (int k = 0; k < 5; ++k) {
    const FastPaths u = ExpectFastOmegaEqualsTheFullComputation(testing::RandomDive(rng, o));
    used.composite += u.composite;
    used.common += u.common;
  }
  EXPECT_GT(used.composite, 0);  // both paths were taken
  EXPECT_GT(used.common, 0);
}

// The human examples move whole limbs at the shoulders and hips: welded forearms, hands,
// shanks and feet ride on the driven upper arms and thighs.
TEST(MassProperties, FastRightHandSideEqualsTheFullComputationOnHumanDives) {
  for (const char* name : {"human_pike_two_and_half", "designed_human_1.5_somersaults_4_twists"}) {
    SCOPED_TRACE(name);
    const auto counts = ExpectFastOmegaEqualsTheFullComputation(
        io::LoadDiveFile(std::string(SALTO_SOURCE_DIR) + "/examples/" + name + ".yaml"));
    EXPECT_GT(counts.composite, 0);  // limbs on moves of their own timing or span
  }
}

// Measured angles (a table of samples, splined) follow one cubic between knots: the spans
// between knots of a stage keep its bodies and sums and change only the cubics.
TEST(MassProperties, FastRightHandSideEqualsTheFullComputationOnMeasuredAngles) {
  const Dive dive = io::LoadDiveFile(std::string(SALTO_SOURCE_DIR) + "/examples/measured_arm.yaml");
  ASSERT_GT(dive.motion.Knots(0, dive.duration).size(), 10u);
  EXPECT_GT(ExpectFastOmegaEqualsTheFullComputation(dive).composite, 10);
}

// Limbs swung by moves of the same timing and profile whose spans agree up to sign (the
// one-armed diver; both arms as mirror images) share one angle u, and the whole body's I and
// A / u' are fitted as polynomials in it; other moves together do not.
TEST(MassProperties, LimbsSwungAlikeShareOneCommonAngle) {
  const FastPaths one_arm = ExpectFastOmegaEqualsTheFullComputation(io::LoadDiveFile(
      std::string(SALTO_SOURCE_DIR) + "/examples/one_arm_1.5_somersaults_2_twists.yaml"));
  EXPECT_EQ(one_arm.common, 2);  // the arm's two moves
  auto arms = [](const std::string& left_to, const std::string& right_to,
                 const std::string& right_profile) {
    const std::string text =
        "body: {preset: human}\n"
        "motion:\n"
        "  left_shoulder_abduction:\n"
        "    start_deg: 10\n"
        "    moves: [{at: 0.1, duration: 0.3, to_deg: " +
        left_to +
        ", profile: cosine}]\n"
        "  right_shoulder_abduction:\n"
        "    start_deg: -30\n"
        "    moves: [{at: 0.1, duration: 0.3, to_deg: " +
        right_to + ", profile: " + right_profile +
        "}]\n"
        "takeoff: {angular_momentum: [5, 60, -3]}\n"
        "duration: 0.6\n";
    return io::ParseDive(text, "arms.yaml");
  };
  EXPECT_EQ(ExpectFastOmegaEqualsTheFullComputation(arms("170", "-190", "cosine")).common, 1);
  EXPECT_EQ(ExpectFastOmegaEqualsTheFullComputation(arms("170", "130", "cosine")).common, 1);
  EXPECT_EQ(ExpectFastOmegaEqualsTheFullComputation(arms("170", "100", "cosine")).common, 0);
  EXPECT_EQ(ExpectFastOmegaEqualsTheFullComputation(arms("170", "130", "quintic")).common, 0);
}

// The right-hand side remembers I^-1 and I^-1 A at the last times it was asked for: a repeated
// time gives the same bits as the first time, more distinct times than the cache holds are
// still right, and a new interval forgets the old one.
TEST(MassProperties, RememberedInertiaTermsAreThoseOfTheirTime) {
  std::mt19937_64 rng(79);
  testing::RandomDiveOptions o;
  o.segments = 6;
  const Dive dive = testing::RandomDive(rng, o);
  detail::DynamicsEngine rhs(dive.body, dive.motion, 1.0), fresh(dive.body, dive.motion, 1.0);
  std::vector<double> b = dive.motion.Breakpoints(0, dive.duration);
  b.insert(b.begin(), 0.0);
  b.push_back(dive.duration);
  const DiveState x{3, -20, 7, 1, 0, 0, 0, 0};
  int moving = 0;
  for (size_t k = 0; k + 1 < b.size(); ++k) {
    rhs.SetInterval(b[k], b[k + 1]);
    if (rhs.interval_is_rigid()) continue;
    ++moving;
    // 40 distinct times, each asked for twice in a row and again 25 times later
    std::vector<double> times;
    for (int i = 0; i < 40; ++i) times.push_back(b[k] + (b[k + 1] - b[k]) * ((i * 17) % 40) / 40.0);
    const long before = rhs.inertia_evaluations();
    std::vector<Eigen::Vector3d> first;
    for (double t : times) {
      first.push_back(rhs.Omega(x, t));
      EXPECT_EQ(rhs.Omega(x, t), first.back()) << t;  // remembered: the same bits
    }
    EXPECT_EQ(rhs.inertia_evaluations() - before, 40);
    for (size_t i = 0; i + 25 < times.size(); ++i)
      EXPECT_EQ(rhs.Omega(x, times[i + 25]), first[i + 25]);
    for (size_t i = 0; i < times.size(); ++i) {
      fresh.SetInterval(b[k], b[k + 1]);
      EXPECT_EQ(fresh.Omega(x, times[i]), first[i]) << times[i];
    }
  }
  EXPECT_GT(moving, 0);
  // after SetInterval the remembered terms of another interval are not used
  rhs.SetInterval(0, dive.duration);
  fresh.SetInterval(0, dive.duration);
  EXPECT_EQ(rhs.Omega(x, 0.5 * dive.duration), fresh.Omega(x, 0.5 * dive.duration));
}

// An rkf78 step makes the segment sums at 10 distinct times of its 13 stages, and the next step
// starts where the last one ended: 9 new times per step.
TEST(MassProperties, OneRungeKuttaStepSumsTheSegmentsAtItsDistinctTimes) {
  std::mt19937_64 rng(80);
  testing::RandomDiveOptions o;
  o.segments = 4;
  const Dive dive = testing::RandomDive(rng, o);
  std::vector<double> b = dive.motion.Breakpoints(0, dive.duration);
  b.insert(b.begin(), 0.0);
  b.push_back(dive.duration);
  detail::DynamicsEngine rhs(dive.body, dive.motion, 1.0);
  size_t k = 0;
  while (k + 1 < b.size()) {
    rhs.SetInterval(b[k], b[k + 1]);
    if (!rhs.interval_is_rigid()) break;
    ++k;
  }
  ASSERT_FALSE(rhs.interval_is_rigid());
  boost::numeric::odeint::runge_kutta_fehlberg78<DiveState> stepper;
  DiveState x{3, -20, 7, 1, 0, 0, 0, 0};
  const double h = (b[k + 1] - b[k]) / 8;
  stepper.do_step(std::ref(rhs), x, b[k], h);
  EXPECT_EQ(rhs.evaluations(), 13);
  EXPECT_EQ(rhs.inertia_evaluations(), 10);
  stepper.do_step(std::ref(rhs), x, b[k] + h, h);
  EXPECT_EQ(rhs.evaluations(), 26);
  EXPECT_EQ(rhs.inertia_evaluations(), 19);
}

// PrepareStages keeps a step's stage terms for StageDerivative: the derivatives are
// operator()'s at the stage times bit for bit, on every path (common angle, general, rigid); stages
// with equal nodes, and a step starting where the one before ended or started, compute nothing
// again; a new interval reuses nothing of the last.
TEST(MassProperties, PreparedStagesGiveTheRightHandSideBitForBit) {
  std::mt19937_64 rng(82);
  testing::RandomDiveOptions o;
  o.segments = 6;
  std::vector<Dive> dives = {io::LoadDiveFile(std::string(SALTO_SOURCE_DIR) +
                                              "/examples/one_arm_1.5_somersaults_2_twists.yaml")};
  for (int i = 0; i < 4; ++i) dives.push_back(testing::RandomDive(rng, o));
  // rkf78's nodes: 13 stages on 10 distinct times
  constexpr std::array<double, 13> c = {0,       2.0 / 27, 1.0 / 9, 1.0 / 6, 5.0 / 12,
                                        1.0 / 2, 5.0 / 6,  1.0 / 6, 2.0 / 3, 1.0 / 3,
                                        1,       0,        1};
  const DiveState x{3, -20, 7, 0.5, 0.5, -0.5, 0.5, 0};
  int paths[4] = {0, 0, 0, 0};  // common angle, -, general, rigid
  for (const Dive& dive : dives) {
    detail::DynamicsEngine staged(dive.body, dive.motion, 2.0), plain(dive.body, dive.motion, 2.0);
    std::vector<double> b = dive.motion.Breakpoints(0, dive.duration);
    b.insert(b.begin(), 0.0);
    b.push_back(dive.duration);
    for (size_t i = 0; i + 1 < b.size(); ++i) {
      staged.SetInterval(b[i], b[i + 1]);
      plain.SetInterval(b[i], b[i + 1]);
      const int path = staged.interval_is_rigid() ? 3 : staged.common_angle() ? 0 : 2;
      ++paths[path];
      const double h = (b[i + 1] - b[i]) / 3;
      // a step (10 new times), a retry from the same start with half the size, the next step
      // from the retry's end (9 new times each: the start is known)
      int n = 0;
      for (const auto& [t, size] :
           {std::pair{b[i], h}, std::pair{b[i], h / 2}, std::pair{b[i] + h / 2, h}}) {
        const long before = staged.inertia_evaluations();
        staged.PrepareStages(t, size, c);
        const long made = staged.inertia_evaluations() - before;
        if (path != 3) {
          EXPECT_EQ(made, n++ == 0 ? 10 : 9);
        }
        for (size_t k = 0; k < c.size(); ++k) {
          DiveState got, want;
          staged.StageDerivative(static_cast<int>(k), x, got);
          plain(x, want, t + c[k] * size);
          EXPECT_EQ(got, want) << "path " << path << " stage " << k;
        }
      }
      // setting an interval forgets the stages: the same start is computed again
      staged.SetInterval(b[i], b[i + 1]);
      const long before = staged.inertia_evaluations();
      staged.PrepareStages(b[i], h / 4, c);
      if (path != 3) {
        EXPECT_EQ(staged.inertia_evaluations() - before, 10);
      }
    }
  }
  EXPECT_GE(paths[0], 2);
  EXPECT_GT(paths[2], 0);
  EXPECT_GT(paths[3], 0);
}

// The velocities of the one-pass kinematics are the time derivatives of its poses: checked
// against differences of positions along the motion for a deep chain.
TEST(MassProperties, SegmentVelocitiesAreDerivativesOfPositions) {
  std::mt19937_64 rng(11);
  testing::RandomDiveOptions o;
  o.segments = 9;
  const Dive dive = testing::RandomDive(rng, o);
  Workspace ws(dive.body), wp(dive.body), wm(dive.body);
  for (double t : {0.13, 0.41, 0.77}) {
    const double h = 1e-6;
    dive.motion.Evaluate(t, ws.q.data(), ws.qdot.data());
    ComputeSegmentKinematics(dive.body, ws.q.data(), ws.qdot.data(), &ws);
    dive.motion.Evaluate(t + h, wp.q.data(), wp.qdot.data());
    ComputeSegmentKinematics(dive.body, wp.q.data(), wp.qdot.data(), &wp);
    dive.motion.Evaluate(t - h, wm.q.data(), wm.qdot.data());
    ComputeSegmentKinematics(dive.body, wm.q.data(), wm.qdot.data(), &wm);
    for (int i = 0; i < dive.body.num_segments(); ++i) {
      const Eigen::Vector3d v_fd = (wp.p_BoScm_B[i] - wm.p_BoScm_B[i]) / (2 * h);
      EXPECT_LT((v_fd - ws.v_BoScm_B[i]).norm(), 1e-7) << "segment " << i;
    }
  }
}

}  // namespace
}  // namespace salto

namespace salto {
namespace {

// The public right-hand side is the engine the simulator integrates: the same derivatives and
// Omega, bit for bit, in every interval of a random dive and of a shipped one.
TEST(MassProperties, PublicRightHandSideIsTheSimulatorsBitForBit) {
  std::mt19937_64 rng(7);
  testing::RandomDiveOptions o;
  o.segments = 7;
  const std::vector<Dive> dives = {
      testing::RandomDive(rng, o),
      io::LoadDiveFile(std::string(SALTO_SOURCE_DIR) + "/examples/human_pike_two_and_half.yaml")};
  for (const Dive& dive : dives) {
    ReducedDynamics rhs(dive.body, dive.motion, 3.0);
    detail::DynamicsEngine engine(dive.body, dive.motion, 3.0);
    std::vector<double> b = dive.motion.Breakpoints(0, dive.duration);
    b.insert(b.begin(), 0.0);
    b.push_back(dive.duration);
    const DiveState x{1, -2, 0.5, 0.5, 0.5, -0.5, 0.5, 0};
    for (size_t i = 0; i + 1 < b.size(); ++i) {
      rhs.SetInterval(b[i], b[i + 1]);
      engine.SetInterval(b[i], b[i + 1]);
      EXPECT_EQ(rhs.interval_is_rigid(), engine.interval_is_rigid());
      for (int k = 0; k <= 8; ++k) {
        const double t = b[i] + (b[i + 1] - b[i]) * k / 8;
        DiveState got, want;
        rhs(x, got, t);
        engine(x, want, t);
        EXPECT_EQ(got, want) << "t = " << t;
        EXPECT_EQ(rhs.Omega(x, t), engine.Omega(x, t));
      }
    }
    EXPECT_EQ(rhs.evaluations(), engine.evaluations());
    EXPECT_EQ(rhs.l_ref(), 3.0);
  }
}

}  // namespace
}  // namespace salto

namespace salto {
namespace {

// InertiaAtShape is Theorem 2's I with the shape held: the full computation's at qdot = 0, bit
// for bit, and independent of the shape velocity the full computation would be given (I is).
TEST(MassProperties, InertiaAtShapeIsTheHeldShapesInertia) {
  std::mt19937_64 rng(11);
  testing::RandomDiveOptions o;
  o.segments = 6;
  const Dive dive = testing::RandomDive(rng, o);
  const int n = dive.body.num_coordinates();
  std::uniform_real_distribution<double> angle(-1.5, 1.5);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q(n), qdot(n);
    for (int i = 0; i < n; ++i) q[i] = angle(rng), qdot[i] = 3 * angle(rng);
    Workspace ws(dive.body);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    EXPECT_EQ(InertiaAtShape(dive.body, q),
              ComputeMassProperties(dive.body, q.data(), zero.data(), &ws).I_Cm_B);
    const Eigen::Matrix3d moving =
        ComputeMassProperties(dive.body, q.data(), qdot.data(), &ws).I_Cm_B;
    EXPECT_LT((InertiaAtShape(dive.body, q) - moving).norm(), 1e-14 * moving.norm());
  }
}

}  // namespace
}  // namespace salto
