// atan2 to 3e-9 rad, inline, for following angles between exact evaluations.
//
// Written by hand because the simulator follows the somersault and twist angles through every
// step of a dive only to count whole turns (the reported angles are evaluated exactly with
// std::atan2 at the ends of the stages and at the samples), and glibc's correctly rounded
// atan2 costs about 130 instructions and a call, three per step: about 6 % of a one-armed dive.
// Boost.Math and Eigen offer no cheaper double atan2. The argument is reduced to
// |w| <= tan(pi/8) by the octant symmetries and atan z = pi/4 + atan((z - 1) / (z + 1)); the
// Taylor series to w^17 (coefficients (-1)^k / (2k + 1), nothing fitted) then leaves less than
// w^19 / 19 < 2.8e-9 (tests/atan2_test.cpp).
#pragma once

#include <algorithm>
#include <cmath>

namespace salto::detail {

/// Its accuracy, rad: |Atan2(y, x) - atan2(y, x)| below this for finite y, x.
inline constexpr double kAtan2Accuracy = 3e-9;

/// atan2(y, x) in [-pi, pi] within kAtan2Accuracy, for finite y and x; 0 at (0, 0).
inline double Atan2(double y, double x) {
  constexpr double kPi = 3.141592653589793;
  constexpr double kTanPi8 = 0.41421356237309503;  // tan(pi / 8) = sqrt(2) - 1
  const double ax = std::abs(x), ay = std::abs(y);
  const double hi = std::max(ax, ay), lo = std::min(ax, ay);
  const double z = hi > 0 ? lo / hi : 0;  // in [0, 1]
  const bool upper = z > kTanPi8;
  const double w = upper ? (z - 1) / (z + 1) : z;  // |w| <= tan(pi / 8)
  const double w2 = w * w;
  double p = 1.0 / 17;
  p = p * w2 - 1.0 / 15;
  p = p * w2 + 1.0 / 13;
  p = p * w2 - 1.0 / 11;
  p = p * w2 + 1.0 / 9;
  p = p * w2 - 1.0 / 7;
  p = p * w2 + 1.0 / 5;
  p = p * w2 - 1.0 / 3;
  double a = w + w * w2 * p;  // atan w
  if (upper) a += kPi / 4;    // atan z
  if (ay > ax) a = kPi / 2 - a;
  if (x < 0) a = kPi - a;
  return std::copysign(a, y);
}

}  // namespace salto::detail
