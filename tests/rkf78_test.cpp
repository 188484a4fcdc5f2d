// detail::Rkf78, salto's Fehlberg 7(8) stepper, against odeint's runge_kutta_fehlberg78 in
// controlled_runge_kutta (the stepper it replaces, and an independent implementation of the same
// method): the same tableau bit for bit, the order conditions, the same accept/reject decisions
// and step sizes step by step, and eighth-order convergence.
#include "detail/rkf78.hpp"

#include <gtest/gtest.h>

#include <array>
// GCC 12 reports odeint's stepper copy as uninitialized (its scratch buffers are resized before
// first use), as in src/simulate.cpp
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <limits>

namespace salto::detail {
namespace {

namespace odeint = boost::numeric::odeint;
using Tableau = Rkf78Tableau;
using State = std::array<double, 8>;

TEST(Rkf78Test, TableauIsOdeintsBitForBit) {
  const odeint::rk78_coefficients_c<double> c;
  const odeint::rk78_coefficients_b<double> b;
  const odeint::rk78_coefficients_db<double> db;
  for (int k = 0; k < Tableau::kStages; ++k) {
    EXPECT_EQ(Tableau::c[k], c[k]) << k;
    EXPECT_EQ(Tableau::b[k], b[k]) << k;
    EXPECT_EQ(Tableau::e[k], db[k]) << k;
  }
  // odeint's rows are separate types; their entries listed in order
  const std::array<double, 78> a = [] {
    std::array<double, 78> all{};
    int n = 0;
    auto put = [&](const auto& row) {
      for (double v : row) all[n++] = v;
    };
    put(odeint::rk78_coefficients_a1<double>());
    put(odeint::rk78_coefficients_a2<double>());
    put(odeint::rk78_coefficients_a3<double>());
    put(odeint::rk78_coefficients_a4<double>());
    put(odeint::rk78_coefficients_a5<double>());
    put(odeint::rk78_coefficients_a6<double>());
    put(odeint::rk78_coefficients_a7<double>());
    put(odeint::rk78_coefficients_a8<double>());
    put(odeint::rk78_coefficients_a9<double>());
    put(odeint::rk78_coefficients_a10<double>());
    put(odeint::rk78_coefficients_a11<double>());
    put(odeint::rk78_coefficients_a12<double>());
    return all;
  }();
  int n = 0;
  for (int k = 1; k < Tableau::kStages; ++k)
    for (int j = 0; j < k; ++j) EXPECT_EQ(Tableau::a[k][j], a[n++]) << k << ", " << j;
}

TEST(Rkf78Test, TableauMeetsTheOrderConditions) {
  // rows sum to the nodes; b and the seventh-order weights b - e integrate c^q exactly for
  // q <= 7, and b meets the conditions of the trees of orders 3 to 5 that are not quadratures
  // (the difference of the orders lies in trees of order 8, which the convergence test below
  // covers). Tolerance: sums of 13 terms of size up to 16, rounded: 1e-13.
  constexpr double kRounding = 1e-13;
  constexpr int s = Tableau::kStages;
  const auto& a = Tableau::a;
  const auto& b = Tableau::b;
  const auto& c = Tableau::c;
  auto A = [&](int i, int j) { return j < i ? a[i][j] : 0.0; };
  for (int k = 0; k < s; ++k) {
    double row = 0;
    for (int j = 0; j < k; ++j) row += a[k][j];
    EXPECT_NEAR(row, c[k], kRounding) << k;
  }
  for (int q = 0; q <= 7; ++q) {
    double high = 0, low = 0;
    for (int k = 0; k < s; ++k) {
      high += b[k] * std::pow(c[k], q);
      low += (b[k] - Tableau::e[k]) * std::pow(c[k], q);
    }
    EXPECT_NEAR(high, 1.0 / (q + 1), kRounding) << q;
    EXPECT_NEAR(low, 1.0 / (q + 1), kRounding) << q;
  }
  double bac = 0, bac2 = 0, bcac = 0, baac = 0;
  for (int i = 0; i < s; ++i)
    for (int j = 0; j < s; ++j) {
      bac += b[i] * A(i, j) * c[j];
      bac2 += b[i] * A(i, j) * c[j] * c[j];
      bcac += b[i] * c[i] * A(i, j) * c[j];
      for (int k = 0; k < s; ++k) baac += b[i] * A(i, j) * A(j, k) * c[k];
    }
  EXPECT_NEAR(bac, 1.0 / 6, kRounding);
  EXPECT_NEAR(bac2, 1.0 / 12, kRounding);
  EXPECT_NEAR(bcac, 1.0 / 8, kRounding);
  EXPECT_NEAR(baac, 1.0 / 24, kRounding);
}

// A nonlinear test system of the dive's shape: a free asymmetric top L' = L x I^-1 L with a
// time-dependent forcing, its orientation quaternion and a phase, 8 components.
void Top(const State& x, State& dxdt, double t) {
  const double wx = x[0] / 1.0 + 0.3 * std::sin(7 * t), wy = x[1] / 2.0,
               wz = x[2] / 3.5 + 0.2 * std::cos(5 * t);
  dxdt[0] = x[1] * wz - x[2] * wy;
  dxdt[1] = x[2] * wx - x[0] * wz;
  dxdt[2] = x[0] * wy - x[1] * wx;
  dxdt[3] = 0.5 * (-x[4] * wx - x[5] * wy - x[6] * wz);
  dxdt[4] = 0.5 * (x[3] * wx + x[5] * wz - x[6] * wy);
  dxdt[5] = 0.5 * (x[3] * wy + x[6] * wx - x[4] * wz);
  dxdt[6] = 0.5 * (x[3] * wz + x[4] * wy - x[5] * wx);
  dxdt[7] = x[0] * wx + x[1] * wy + x[2] * wz;
}

constexpr State kStart = {0.3, 2.0, 0.4, 1, 0, 0, 0, 0};

TEST(Rkf78Test, StepsAsOdeintsControlledStepper) {
  // along a run with rejections (a first step far too large), odeint's stepper tries each step
  // from the same state, time and size: the same decision, and to rounding the same state and
  // suggested size. Tolerances: the two sum the stages in a different order, so states agree to
  // a few rounding errors of an order-one state, 1e-14; the error estimate is a difference that
  // cancels to about tol, so its relative rounding is about eps / tol, and the sizes, as its
  // -1/8 (-1/6) power, agree to a fraction of that (measured: 0.01 .. 0.06 eps / tol).
  constexpr double kSizeRounding = 0.25 * std::numeric_limits<double>::epsilon();
  for (double tol : {1e-6, 1e-10, 1e-13}) {
    Rkf78<8> ours(tol, tol);
    auto theirs = odeint::make_controlled(tol, tol, odeint::runge_kutta_fehlberg78<State>());
    State x = kStart;
    double t = 0, dt = 1.0;
    int rejected = 0, accepted = 0;
    double worst_dt = 0;
    while (t < 5) {
      State y = x;
      double s = t, ds = dt;
      const bool ok = ours.TryStep(Top, x, t, dt) == StepResult::kAccepted;
      const bool theirs_ok = theirs.try_step(Top, y, s, ds) == odeint::success;
      ASSERT_EQ(ok, theirs_ok) << "tol " << tol << " at t = " << t;
      (ok ? accepted : rejected) += 1;
      ASSERT_EQ(t, s);
      worst_dt = std::max(worst_dt, std::abs(dt - ds) / ds);
      for (int i = 0; i < 8; ++i) ASSERT_NEAR(x[i], y[i], 1e-14) << i;
    }
    EXPECT_LT(worst_dt, kSizeRounding / tol) << tol;
    EXPECT_GT(rejected, 0) << tol;
    EXPECT_GT(accepted, 5) << tol;
  }
}

TEST(Rkf78Test, ConvergesAtEighthOrder) {
  // fixed steps to t = 1 with n and 2n steps against a reference of 4096 steps: the error ratio
  // tends to 2^8 = 256; at these step sizes it lies within [180, 330]
  auto run = [](int n) {
    Rkf78<8> stepper(1, 1);
    State x = kStart;
    for (int k = 0; k < n; ++k) stepper.DoStep(Top, x, static_cast<double>(k) / n, 1.0 / n);
    return x;
  };
  const State ref = run(4096);
  auto error = [&](int n) {
    const State x = run(n);
    double worst = 0;
    for (int i = 0; i < 8; ++i) worst = std::max(worst, std::abs(x[i] - ref[i]));
    return worst;
  };
  const double coarse = error(8), fine = error(16);
  EXPECT_GT(coarse / fine, 180);
  EXPECT_LT(coarse / fine, 330);
  EXPECT_LT(fine, 1e-8);
}

}  // namespace
}  // namespace salto::detail
