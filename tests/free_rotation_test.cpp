// The closed-form torque-free rotation (include/salto/free_rotation.hpp) against an independent
// numerical integration, its invariants, the Euler top's closed forms of theory/euler_top
// (period, Montgomery's rotation), finite differences, and the cases where it must decline.
#include "salto/free_rotation.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <random>
// GCC 12 reports odeint's stepper copy as maybe-uninitialized (as in src/simulate.cpp)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
#include <boost/numeric/odeint.hpp>

#include "salto/theory/euler_top.hpp"

namespace salto {
namespace {

// rkf78 at 1e-14 over a few periods errs by ~1e-13; the closed form by rounding (~1e-14 per
// elliptic function, more near the separatrix where K(k) grows)
constexpr double kAgainstIntegration = 1e-11;
// |L|, E and l_W are constant to rounding of a few operations on order-one numbers
constexpr double kInvariant = 1e-13;

using State = std::array<double, 7>;  // L_B, q_WB (w, x, y, z)

// The same equations integrated directly: L' = L x I^-1 L, q' = q (0, Omega) / 2.
void Integrate(const Eigen::Matrix3d& I_B, const Eigen::Vector3d& L0, double T, Eigen::Vector3d* L,
               Eigen::Quaterniond* q) {
  const Eigen::Matrix3d J = I_B.inverse();
  auto rhs = [&](const State& x, State& d, double) {
    const Eigen::Vector3d Lx(x[0], x[1], x[2]);
    const Eigen::Vector3d W = J * Lx;
    const Eigen::Vector3d Ld = Lx.cross(W);
    const Eigen::Quaterniond qd =
        Eigen::Quaterniond(x[3], x[4], x[5], x[6]) * Eigen::Quaterniond(0, W.x(), W.y(), W.z());
    d = {Ld.x(), Ld.y(), Ld.z(), 0.5 * qd.w(), 0.5 * qd.x(), 0.5 * qd.y(), 0.5 * qd.z()};
  };
  State x{L0.x(), L0.y(), L0.z(), 1, 0, 0, 0};
  namespace odeint = boost::numeric::odeint;
  odeint::integrate_adaptive(
      odeint::make_controlled(1e-14, 1e-14, odeint::runge_kutta_fehlberg78<State>()), rhs, x, 0.0,
      T, 1e-4);
  *L = Eigen::Vector3d(x[0], x[1], x[2]);
  *q = Eigen::Quaterniond(x[3], x[4], x[5], x[6]).normalized();
}

struct Case {
  Eigen::Matrix3d I_B;
  Eigen::Vector3d J, L0;
};

// Random bodies in random orientations, with random momenta; every third one symmetric.
std::vector<Case> RandomCases(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), moment(0.5, 12);
  std::vector<Case> cases;
  while (static_cast<int>(cases.size()) < n) {
    Eigen::Vector3d J(moment(rng), moment(rng), moment(rng));
    if (cases.size() % 3 == 2) J.y() = J.x();  // a symmetric top
    const Eigen::Matrix3d R =
        Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized())
            .toRotationMatrix();
    const Eigen::Vector3d L0 = 30 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    cases.push_back({R * J.asDiagonal() * R.transpose(), J, L0});
  }
  return cases;
}

TEST(FreeRotation, AgreesWithNumericalIntegration) {
  int solved = 0;
  for (const Case& c : RandomCases(30, 5)) {
    const std::optional<FreeRotation> f = FreeRotation::Make(c.I_B, c.L0);
    if (!f) continue;  // the rare near-separatrix draw
    ++solved;
    for (double T : {0.1, 0.7, std::min(3 * f->period(), 10.0)}) {
      Eigen::Vector3d L, L_ode;
      Eigen::Quaterniond q, q_ode;
      f->At(T, &L, &q);
      Integrate(c.I_B, c.L0, T, &L_ode, &q_ode);
      EXPECT_LT((L - L_ode).norm(), kAgainstIntegration * f->l()) << T;
      EXPECT_LT(q.angularDistance(q_ode), kAgainstIntegration) << T;
      EXPECT_LT((f->Momentum(T) - L).norm(), 1e-15 * f->l());
      EXPECT_LT(f->Rotation(T).angularDistance(q), 1e-15);
    }
  }
  EXPECT_GE(solved, 25);
}

TEST(FreeRotation, KeepsItsInvariants) {
  for (const Case& c : RandomCases(12, 6)) {
    const std::optional<FreeRotation> f = FreeRotation::Make(c.I_B, c.L0);
    if (!f) continue;
    const double l = c.L0.norm(), E = 0.5 * c.L0.dot(c.I_B.inverse() * c.L0);
    EXPECT_NEAR(f->energy(), E, kInvariant * E);
    for (double t = 0; t < 5; t += 0.37) {
      Eigen::Vector3d L;
      Eigen::Quaterniond q;
      f->At(t, &L, &q);
      EXPECT_NEAR(L.norm(), l, kInvariant * l);
      EXPECT_NEAR(0.5 * L.dot(c.I_B.inverse() * L), E, kInvariant * E);
      EXPECT_LT((q * L - c.L0).norm(), kInvariant * 10 * l);  // l_W fixed in space
      EXPECT_NEAR(q.norm(), 1, 1e-15);
    }
  }
}

// Period and rotation per period from theory::SolveEulerTop (complete elliptic integrals,
// Lemma 5 and Montgomery's formula, derived independently), and L_B back after one period.
TEST(FreeRotation, PeriodAndTurnAreTheEulerTopsClosedForms) {
  for (const Case& c : RandomCases(15, 7)) {
    const std::optional<FreeRotation> f = FreeRotation::Make(c.J.asDiagonal(), c.L0);
    if (!f) continue;
    const theory::EulerTopOrbit o = theory::SolveEulerTop(c.J, c.L0);
    EXPECT_NEAR(f->period(), o.period, 1e-12 * o.period);
    EXPECT_NEAR(f->Turn(f->period()), o.rotation, 1e-11 * o.rotation);
    EXPECT_LT((f->Momentum(f->period()) - c.L0).norm(), 1e-12 * c.L0.norm());
    // one period turns the body by `rotation` about l: q L0 = L0 and the turn's angle
    const Eigen::Quaterniond q = f->Rotation(f->period());
    const Eigen::AngleAxisd turned(o.rotation, c.L0.normalized());
    EXPECT_LT(q.angularDistance(Eigen::Quaterniond(turned)), 1e-11);
  }
}

TEST(FreeRotation, MomentumSolvesEulersEquation) {
  for (const Case& c : RandomCases(6, 8)) {
    const std::optional<FreeRotation> f = FreeRotation::Make(c.I_B, c.L0);
    if (!f) continue;
    const double h = 1e-5;  // central difference: error h^2 |L'''| ~ 1e-10 l, rounding 1e-11 l
    for (double t : {0.2, 1.3, 2.9}) {
      const Eigen::Vector3d L = f->Momentum(t);
      const Eigen::Vector3d dL = (f->Momentum(t + h) - f->Momentum(t - h)) / (2 * h);
      const Eigen::Vector3d euler = L.cross(c.I_B.inverse() * L);
      EXPECT_LT((dL - euler).norm(), 1e-7 * (1 + euler.norm())) << t;
    }
  }
}

// The addition theorems advance L_B along evenly spaced times as the exact evaluation does.
TEST(FreeRotation, StepperFollowsTheExactMomentum) {
  for (const Case& c : RandomCases(6, 9)) {
    const std::optional<FreeRotation> f = FreeRotation::Make(c.I_B, c.L0);
    if (!f) continue;
    const double dt = f->period() / 23;
    FreeRotation::Stepper s = f->Steps(0.4, dt);
    for (int k = 0; k < 200; ++k, s.Next())
      EXPECT_LT((s.momentum() - f->Momentum(0.4 + k * dt)).norm(), 1e-12 * f->l()) << k;
  }
}

// Started at t = 0 the stepper takes the elliptic functions from L_B(0) itself; its lifted
// frames are R_XB0 Lift(momentum()), and At's turn is Turn, on random bodies and a steady one.
TEST(FreeRotation, StepperFromTheStartAndItsLiftedFrames) {
  std::vector<Case> cases = RandomCases(6, 10);
  cases.push_back({Eigen::Vector3d(6.0, 5.0, 1.5).asDiagonal(), {6, 5, 1.5}, {0, 0, 30}});
  const Eigen::Matrix3d R_XB0 =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  int checked = 0;
  for (const Case& c : cases) {
    const std::optional<FreeRotation> f = FreeRotation::Make(c.I_B, c.L0);
    if (!f) continue;
    ++checked;
    const double dt = std::isfinite(f->period()) ? f->period() / 19 : 0.1;
    FreeRotation::Stepper s = f->Steps(0, dt, R_XB0);
    for (int k = 0; k < 60; ++k, s.Next()) {
      // the stepper's drift (1e-12 of l, StepperFollowsTheExactMomentum) bounds both
      EXPECT_LT((s.momentum() - f->Momentum(k * dt)).norm(), 1e-12 * f->l()) << k;
      EXPECT_LT((s.lifted() - R_XB0 * f->Lift(f->Momentum(k * dt))).norm(), 1e-11) << k;
      double turn = NAN;
      Eigen::Vector3d L;
      Eigen::Quaterniond q;
      f->At(k * dt, &L, &q, &turn);
      EXPECT_EQ(turn, f->Turn(k * dt));
    }
  }
  EXPECT_GE(checked, 5);
}

// Where L_B(0) has no component on axis a, tau0 sits at a quarter period, where Boost's
// Jacobi functions need the shift of FreeRotation::Elliptic: L_B(0) must come back exactly.
TEST(FreeRotation, StartsAtTheGivenMomentumAtAQuarterPeriod) {
  const Eigen::Vector3d J(11.0, 10.5, 1.1);
  for (double tilt_deg : {3.0, 8.0, 30.0}) {
    const double a = tilt_deg * std::numbers::pi / 180;
    const Eigen::Vector3d L0 = 60 * Eigen::Vector3d(0, std::cos(a), std::sin(a));
    const std::optional<FreeRotation> f = FreeRotation::Make(J.asDiagonal(), L0);
    ASSERT_TRUE(f);
    EXPECT_LT((f->Momentum(0) - L0).norm(), 1e-14 * 60);
    Eigen::Vector3d L;
    Eigen::Quaterniond q;
    Integrate(J.asDiagonal(), L0, 0.05, &L, &q);
    EXPECT_LT((f->Momentum(0.05) - L).norm(), kAgainstIntegration * 60);
  }
}

TEST(FreeRotation, SteadyRotationAboutAPrincipalAxis) {
  const Eigen::Vector3d J(6.0, 5.0, 1.5);
  for (const Eigen::Vector3d& L0 : {Eigen::Vector3d(0, 0, 30), Eigen::Vector3d(-40, 0, 0)}) {
    const std::optional<FreeRotation> f = FreeRotation::Make(J.asDiagonal(), L0);
    ASSERT_TRUE(f);
    const double rate = L0.norm() / (L0.z() != 0 ? J.z() : J.x());
    EXPECT_EQ(f->Momentum(2.0), L0);
    const Eigen::Quaterniond spun(Eigen::AngleAxisd(2.0 * rate, L0.normalized()));
    EXPECT_LT(f->Rotation(2.0).angularDistance(spun), 1e-14);
  }
}

// The closed form declines where it loses accuracy; the simulator integrates there instead.
TEST(FreeRotation, DeclinesTheSeparatrixSphericalBodiesAndRest) {
  const Eigen::Matrix3d I = Eigen::Vector3d(11.0, 10.5, 1.1).asDiagonal();
  EXPECT_FALSE(FreeRotation::Make(I, Eigen::Vector3d(0, 40, 0)));  // on the middle axis
  EXPECT_FALSE(FreeRotation::Make(I, Eigen::Vector3d::Zero()));
  EXPECT_FALSE(FreeRotation::Make(4 * Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 2, 3)));
  // 1 - k^2 falls below its bound as L_B nears the separatrix of the middle axis
  const double kc2_min = FreeRotation::kMinComplementaryParameter;
  int declined = 0, accepted = 0;
  for (double tilt : {1e-1, 1e-2, 1e-3, 1e-4}) {
    const Eigen::Vector3d L0(0, 40 * std::cos(tilt), 40 * std::sin(tilt));
    const std::optional<FreeRotation> f = FreeRotation::Make(I, L0);
    if (!f) {
      ++declined;
      continue;
    }
    ++accepted;
    Eigen::Vector3d L;
    Eigen::Quaterniond q;
    Integrate(I, L0, 1.0, &L, &q);
    EXPECT_LT((f->Momentum(1.0) - L).norm(), 1e-10 * 40) << tilt;
    EXPECT_LT(f->Rotation(1.0).angularDistance(q), 1e-10) << tilt;
  }
  EXPECT_GT(declined, 0) << kc2_min;
  EXPECT_GT(accepted, 0);
}

}  // namespace
}  // namespace salto
