#include "salto/theory/euler_top.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <boost/math/special_functions/ellint_rf.hpp>
#include <boost/math/special_functions/ellint_rj.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace salto::theory {
namespace {

using Family = EulerTopOrbit::Family;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTwoPi = 2 * std::numbers::pi;

// Double-double arithmetic (unevaluated sum hi + lo), only for the sign and size of the
// distance from the separatrix, which cancels when the orbit is close to it.
struct DoubleDouble {
  double hi;
  double lo;
};

DoubleDouble FastTwoSum(double a, double b) {  // requires |a| >= |b| or a == 0
  const double s = a + b;
  return {s, b - (s - a)};
}

DoubleDouble TwoSum(double a, double b) {
  const double s = a + b;
  const double bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

DoubleDouble TwoProduct(double a, double b) {
  const double p = a * b;
  return {p, std::fma(a, b, -p)};
}

DoubleDouble Multiply(const DoubleDouble& a, const DoubleDouble& b) {
  DoubleDouble p = TwoProduct(a.hi, b.hi);
  p.lo += a.hi * b.lo + a.lo * b.hi;
  return FastTwoSum(p.hi, p.lo);
}

DoubleDouble Add(const DoubleDouble& a, const DoubleDouble& b) {
  DoubleDouble s = TwoSum(a.hi, b.hi);
  s.lo += a.lo + b.lo;
  return FastTwoSum(s.hi, s.lo);
}

void ValidateMoments(const Eigen::Vector3d& J) {
  for (int i = 0; i < 3; ++i) {
    if (!(std::isfinite(J[i]) && J[i] > 0)) {
      throw std::invalid_argument("SolveEulerTop: principal moments must be positive and finite");
    }
  }
}

// Body-axis indices ordered by moment, smallest first (stable for ties).
std::array<int, 3> SortAxes(const Eigen::Vector3d& J) {
  std::array<int, 3> idx = {0, 1, 2};
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return J[a] < J[b]; });
  return idx;
}

// |1/Ja - 1/Jb|, relatively accurate (the difference of the moments is formed first).
double InverseGap(double Ja, double Jb) { return std::abs(Jb - Ja) / (Ja * Jb); }

// The closed forms for a periodic orbit round axis 1 (moment J1), with middle moment J2 and
// the third moment J3, in terms of inverse-moment gaps (docs/theory.md):
//   D12 = |1/J1 - 1/J2|, D23 = |1/J2 - 1/J3|, D13 = |1/J1 - 1/J3| = D12 + D23,
//   delta = |2E/l^2 - 1/J2| in (0, D12]  (distance from the separatrix),
//   eps = |1/J1 - 2E/l^2| = D12 - delta (distance from the pole), sigma = +1 (J1 smallest)
//   or -1 (J1 largest). delta and eps are passed separately: each is computed from the
//   inputs without cancellation where it is small.
void PeriodicOrbit(double J1, double J2, double J3, double delta, double eps, double l,
                   double sigma, EulerTopOrbit& o) {
  namespace bm = boost::math;
  const double D12 = InverseGap(J1, J2);
  const double D23 = InverseGap(J2, J3);
  const double D13 = InverseGap(J1, J3);
  const double D23_delta = D23 + delta;
  // m = n / (1 + 2h/rho), 1 - m = 2h (1 + rho^2) / (2h + rho), n = 1 - 2 h rho, where
  // 2h/rho = delta/D23 and 2 h rho = delta/D12.
  o.m = eps * D23 / (D12 * D23_delta);
  o.m_complement = delta * D13 / (D12 * D23_delta);
  o.h = delta / (2 * std::sqrt(D12 * D23));        // +inf when D23 = 0 (symmetric)
  const double root = std::sqrt(D12 * D23_delta);  // = mu / (J2 g)
  // Carlson forms: K(m) = RF(0, 1-m, 1), Pi(n|m) - K(m) = (n/3) RJ(0, 1-m, 1, 1-n).
  const double K = bm::ellint_rf(0.0, o.m_complement, 1.0);
  o.period = 4 * K / (l * root);
  const double n = eps / D12;
  const double one_minus_n = delta / D12;
  const double pi_minus_k =
      eps > 0 ? n / 3 * bm::ellint_rj(0.0, o.m_complement, 1.0, one_minus_n) : 0.0;
  // S_cap = 8 h g (Pi(n|m) - K(m)), 8 h g = 4 delta / root.
  o.cap_solid_angle = 4 * delta / root * pi_minus_k;
  o.solid_angle = sigma * (kTwoPi - o.cap_solid_angle);
  // Rotation without the cancellation in 2 E T / l - S: with N = -D23/D12,
  //   rotation = l T / J1 - sigma 4 D13 Pi(N|m) / root,
  //   Pi(N|m) = K(m) + (N/3) RJ(0, 1-m, 1, 1-N).
  const double pi_N = K - D23 / (3 * D12) * bm::ellint_rj(0.0, o.m_complement, 1.0, D13 / D12);
  o.rotation = l * o.period / J1 - sigma * 4 * D13 * pi_N / root;
  o.rotation_number = o.rotation / kTwoPi;
}

void SetNoOrbit(EulerTopOrbit& o);

// A spherical top: every L_B is steady and no orbit closes.
EulerTopOrbit& SetSpherical(EulerTopOrbit& o) {
  o.family = EulerTopOrbit::Family::kSpherical;
  o.steady = true;
  SetNoOrbit(o);
  o.rotation = kInf;
  o.rotation_number = kInf;
  return o;
}

void SetNoOrbit(EulerTopOrbit& o) {
  o.period = kInf;
  o.cap_solid_angle = kNaN;
  o.solid_angle = kNaN;
  o.rotation = kNaN;
  o.rotation_number = kNaN;
  o.m = kNaN;
  o.m_complement = kNaN;
  o.h = kNaN;
}

// 2E/l^2 = 1/J_mid: the separatrix (three distinct moments) or the equator of a symmetric top
// round its unique axis `unique_axis` (-1 for three distinct moments).
void SetSeparatrix(int unique_axis, EulerTopOrbit& o) {
  o.family = Family::kSeparatrix;
  o.period = kInf;
  o.rotation = kInf;
  o.rotation_number = kInf;
  if (unique_axis >= 0) {
    o.axis = unique_axis;
    o.steady = true;
    o.cap_solid_angle = kTwoPi;
    o.solid_angle = 0;
    o.m = 0;
    o.m_complement = 1;
    o.h = kNaN;
  } else {
    o.axis = -1;
    o.cap_solid_angle = kNaN;
    o.solid_angle = kNaN;
    o.m = 1;
    o.m_complement = 0;
    o.h = 0;
  }
}

// The unique axis of a symmetric top (two equal moments, the third different), else -1.
int UniqueAxis(const Eigen::Vector3d& J, const std::array<int, 3>& idx) {
  if (J[idx[0]] == J[idx[1]]) return idx[2];
  if (J[idx[1]] == J[idx[2]]) return idx[0];
  return -1;
}

}  // namespace

EulerTopOrbit SolveEulerTop(const Eigen::Vector3d& J, const Eigen::Vector3d& L_B) {
  ValidateMoments(J);
  if (!L_B.allFinite()) throw std::invalid_argument("SolveEulerTop: L_B must be finite");
  EulerTopOrbit o;
  o.energy = 0.5 * (L_B[0] * L_B[0] / J[0] + L_B[1] * L_B[1] / J[1] + L_B[2] * L_B[2] / J[2]);
  const double L_max = L_B.cwiseAbs().maxCoeff();
  if (L_max == 0) {
    o.family = Family::kAtRest;
    o.steady = true;
    SetNoOrbit(o);
    return o;
  }
  // Everything but l and E depends on the direction of L_B only: work with L_B scaled by a
  // power of two (exact) to order one, so that no square overflows or underflows.
  const double scale = std::ldexp(1.0, std::ilogb(L_max));
  const Eigen::Vector3d L = L_B / scale;
  const double l2 = L.squaredNorm();
  o.l = scale * std::sqrt(l2);
  const std::array<int, 3> idx = SortAxes(J);
  const int s = idx[0], mid = idx[1], big = idx[2];
  const double Js = J[s], Jm = J[mid], Jb = J[big];
  if (Js == Jb) return SetSpherical(o);
  // (2E/l^2 - 1/Jm) l^2 Js Jm Jb = (Jm - Js) Jb Ls^2 + (Jm - Jb) Js Lb^2, in double-double.
  const DoubleDouble term_s =
      Multiply(Multiply(TwoSum(Jm, -Js), {Jb, 0.0}), TwoProduct(L[s], L[s]));
  const DoubleDouble term_b =
      Multiply(Multiply(TwoSum(Jm, -Jb), {Js, 0.0}), TwoProduct(L[big], L[big]));
  const DoubleDouble num = Add(term_s, term_b);
  const double offset = num.hi + num.lo;
  if (offset == 0) {
    SetSeparatrix(UniqueAxis(J, idx), o);
    if (o.axis < 0) o.steady = L[s] == 0 && L[big] == 0;
    return o;
  }
  const double delta = std::abs(offset) / (l2 * Js * Jm * Jb);
  const double u_mid2 = L[mid] * L[mid] / l2;
  if (offset > 0) {
    o.family = Family::kAroundSmallest;
    o.axis = s;
    const double eps = InverseGap(Js, Jm) * u_mid2 + InverseGap(Js, Jb) * L[big] * L[big] / l2;
    o.steady = eps == 0;
    PeriodicOrbit(Js, Jm, Jb, delta, eps, o.l, +1, o);
  } else {
    o.family = Family::kAroundLargest;
    o.axis = big;
    const double eps = InverseGap(Jb, Jm) * u_mid2 + InverseGap(Jb, Js) * L[s] * L[s] / l2;
    o.steady = eps == 0;
    PeriodicOrbit(Jb, Jm, Js, delta, eps, o.l, -1, o);
  }
  return o;
}

EulerTopOrbit SolveEulerTopAtEnergy(const Eigen::Vector3d& J, double energy, double l) {
  ValidateMoments(J);
  if (!(std::isfinite(energy) && std::isfinite(l) && l >= 0)) {
    throw std::invalid_argument("SolveEulerTopAtEnergy: energy and l must be finite, l >= 0");
  }
  EulerTopOrbit o;
  o.energy = energy;
  o.l = l;
  if (l == 0) {
    if (energy != 0) {
      throw std::invalid_argument("SolveEulerTopAtEnergy: l = 0 requires energy = 0");
    }
    o.family = Family::kAtRest;
    o.steady = true;
    SetNoOrbit(o);
    return o;
  }
  const std::array<int, 3> idx = SortAxes(J);
  const int s = idx[0], mid = idx[1], big = idx[2];
  const double Js = J[s], Jm = J[mid], Jb = J[big];
  const double ks = 1 / Js, km = 1 / Jm, kb = 1 / Jb;
  double e = 2 * energy / (l * l);
  constexpr double kSlack = 8 * std::numeric_limits<double>::epsilon();
  if (e > ks * (1 + kSlack) || e < kb * (1 - kSlack)) {
    throw std::invalid_argument(
        "SolveEulerTopAtEnergy: energy outside [l^2/(2 J_max), l^2/(2 J_min)]");
  }
  e = std::clamp(e, kb, ks);
  if (Js == Jb) return SetSpherical(o);
  const double offset = e - km;
  if (offset == 0) {
    SetSeparatrix(UniqueAxis(J, idx), o);
    return o;
  }
  const double delta = std::abs(offset);
  if (offset > 0) {
    o.family = Family::kAroundSmallest;
    o.axis = s;
    const double eps = ks - e;
    o.steady = eps == 0;
    PeriodicOrbit(Js, Jm, Jb, delta, eps, l, +1, o);
  } else {
    o.family = Family::kAroundLargest;
    o.axis = big;
    const double eps = e - kb;
    o.steady = eps == 0;
    PeriodicOrbit(Jb, Jm, Js, delta, eps, l, -1, o);
  }
  return o;
}

std::string CheckTopInput(const Eigen::Vector3d& J, const Eigen::Vector3d& L_B,
                          std::string* field) {
  // beyond these, products such as l^2 / J overflow or underflow (a null energy otherwise)
  constexpr double kMaxMoment = 1e9, kMinMoment = 1e-9;      // kg m^2
  constexpr double kMaxMomentum = 1e9, kMinMomentum = 1e-9;  // kg m^2/s
  *field = "inertia";
  for (double j : J)
    if (!(j > 0))
      return fmt::format("found {}; principal moments must be positive (kg m^2)", j);
  for (double j : J)
    if (j < kMinMoment || j > kMaxMoment)
      return fmt::format("found {}; principal moments must be from 1e-9 to 1e9 kg m^2", j);
  const double slack = 1e-9 * J.sum();
  for (int i = 0; i < 3; ++i)
    if (J[(i + 1) % 3] + J[(i + 2) % 3] < J[i] - slack)
      return fmt::format(
          "{}, {}, {} break the triangle inequality ({} + {} < {}): no rigid body has them", J[0],
          J[1], J[2], J[(i + 1) % 3], J[(i + 2) % 3], J[i]);
  *field = "momentum";
  for (double x : L_B)
    if (!(std::abs(x) <= kMaxMomentum))
      return fmt::format("found {}; components must be at most 1e9 kg m^2/s in magnitude", x);
  // |L| without underflow: (1e-300, 0, 0) has a length, and (1e-9, 0, 0) exactly 1e-9
  const double scale = L_B.cwiseAbs().maxCoeff();
  if (const double l = scale > 0 ? scale * (L_B / scale).norm() : 0; l > 0 && l < kMinMomentum)
    return fmt::format("|L| = {} kg m^2/s; it must be 0 or at least 1e-9 kg m^2/s", l);
  field->clear();
  return "";
}

const char* FamilyName(EulerTopOrbit::Family family) {
  using F = EulerTopOrbit::Family;
  switch (family) {
    case F::kAroundSmallest:
      return "around_smallest";
    case F::kAroundLargest:
      return "around_largest";
    case F::kSeparatrix:
      return "separatrix";
    case F::kSpherical:
      return "spherical";
    case F::kAtRest:
      break;
  }
  return "at_rest";
}

}  // namespace salto::theory
