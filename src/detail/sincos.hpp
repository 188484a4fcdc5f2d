// Sine and cosine of one angle together, inline and branch-free for the angles of a dive.
//
// Written by hand because the shape terms of a move need sin and cos of two angles per
// evaluation (the profile's and the limb's), and glibc's sincos, which reduces any double
// exactly, costs about 110 instructions and a call: a quarter of an evaluation. Eigen 3.4
// vectorises sin and cos for float only, and SLEEF's scalar sincos measured slower here.
// Angles here are bounded (a few turns), so a three-part Cody-Waite reduction is exact
// enough, and Taylor polynomials (coefficients (-1)^k / n!, nothing fitted) of degree 17
// and 16 on |r| <= pi/4 leave truncation errors below 1e-19. Accuracy for |x| <= 2^10 pi/2
// (256 turns): within 0.8 ulp of the exact value, except within about 1e-20 rad of a zero,
// where the reduction's rounding (below 1e-22 absolute) dominates (tests/sincos_test.cpp).
// Larger or non-finite x go to std::sin and std::cos.
#pragma once

#include <cmath>

namespace salto::detail {

// The fast path's range, rad.
inline constexpr double kSinCosRange = 0x1p10 * 1.5707963267948966;

/// *s = sin x, *c = cos x for |x| <= kSinCosRange (rad), without branches, so that a loop of
/// these vectorises.
inline void SinCosInRange(double x, double* s, double* c) {
  // pi/2 = kPio2a + kPio2b + kPio2c, the first two with 33 significant bits, so that n times
  // either is exact for |n| < 2^20 (here |n| <= 2^10)
  constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
  constexpr double kPio2a = 0x1.921fb544p+0;
  constexpr double kPio2b = 0x1.0b4611a6p-34;
  constexpr double kPio2c = 0x1.3198a2e037073p-69;
  // nearest integers by the 1.5 2^52 shift (round to nearest even, no libm call): n to x 2/pi,
  // and m = n - 4 round(n / 4) in {-2, ..., 2}, n's quadrant
  constexpr double kShift = 0x1.8p52;
  const double n = (x * kTwoOverPi + kShift) - kShift;
  const double m = n - 4 * ((0.25 * n + kShift) - kShift);
  // r + r_lo = x - n pi/2: a is exact (Sterbenz), and r_lo keeps what rounding r drops
  const double a = x - n * kPio2a, tail = n * kPio2b + n * kPio2c;
  const double r = a - tail;
  const double r_lo = (a - r) - tail;
  const double z = r * r;
  // sin(r + r_lo) = r + r z P(z) + r_lo cos r, terms to r^17
  const double ps =
      -1.0 / 6 +
      z * (1.0 / 120 +
           z * (-1.0 / 5040 + z * (1.0 / 362880 + z * (-1.0 / 39916800 +
                                                       z * (1.0 / 6227020800 +
                                                            z * (-1.0 / 1307674368000 +
                                                                 z * (1.0 / 355687428096000)))))));
  const double sr = r + (r * z * ps + r_lo * (1 - 0.5 * z));
  // cos(r + r_lo) = 1 - z/2 + z^2 Q(z) - r r_lo, terms to r^16; 1 - z/2 formed with its
  // rounding error kept
  const double qc =
      1.0 / 24 +
      z * (-1.0 / 720 +
           z * (1.0 / 40320 +
                z * (-1.0 / 3628800 + z * (1.0 / 479001600 + z * (-1.0 / 87178291200 +
                                                                  z * (1.0 / 20922789888000))))));
  const double hz = 0.5 * z;
  const double w = 1 - hz;
  const double cr = w + (((1 - w) - hz) + (z * z * qc - r * r_lo));
  // x = r + n pi/2 by the addition theorems, with cos and sin of n pi/2 = m pi/2 in {-1, 0, 1}
  // (exact small integers): each sum has one exact zero term
  const double cos_n = 1 - std::abs(m), sin_n = m * (2 - std::abs(m));
  *s = sr * cos_n + cr * sin_n;
  *c = cr * cos_n - sr * sin_n;
}

/// *s = sin x, *c = cos x, x in rad.
inline void SinCos(double x, double* s, double* c) {
  if (std::abs(x) <= kSinCosRange) return SinCosInRange(x, s, c);
  *s = std::sin(x);
  *c = std::cos(x);
}

/// s[i] = sin x[i], c[i] = cos x[i] for i < n, the same values as SinCos; vectorised when
/// every x[i] is in range. x may be s or c.
inline void SinCos(const double* x, int n, double* s, double* c) {
  int outside = 0;
  for (int i = 0; i < n; ++i) outside += !(std::abs(x[i]) <= kSinCosRange);
  if (outside == 0) {
    for (int i = 0; i < n; ++i) SinCosInRange(x[i], &s[i], &c[i]);
  } else {
    for (int i = 0; i < n; ++i) SinCos(x[i], &s[i], &c[i]);
  }
}

}  // namespace salto::detail
