// detail::SinCos against the x87 extended-precision sinl and cosl (64-bit significands, so
// a reference 2^11 times finer than a double's ulp), and by its symmetries.
#include "detail/sincos.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace salto::detail {
namespace {

// The fast path's range: 256 turns.
constexpr double kRange = 1024 * std::numbers::pi / 2;
// Its accuracy as documented in sincos.hpp: 0.8 ulp of the exact value (0.785 measured on
// 8 million random angles; a Cody-Waite reduction kept to double-double and Taylor polynomials
// whose truncation is below 1e-19), and 1e-22 absolute from the reduction's rounding, which
// only shows within ~1e-20 rad of a zero.
constexpr double kUlps = 0.8;
constexpr double kAbsolute = 1e-22;

// |y - exact| in units of the double ulp at exact (2^-52 |exact| rounded down to a power of 2).
double UlpError(double y, long double exact) {
  const double e = static_cast<double>(exact);
  if (e == 0) return y == 0 ? 0 : INFINITY;
  const double ulp = std::ldexp(1.0, std::ilogb(e) - 52);
  return static_cast<double>(std::abs(static_cast<long double>(y) - exact)) / ulp;
}

void ExpectAccurate(double x) {
  double s, c;
  SinCos(x, &s, &c);
  const long double xs = x, es = std::sin(xs), ec = std::cos(xs);
  const double abs_s = static_cast<double>(std::abs(s - es));
  const double abs_c = static_cast<double>(std::abs(c - ec));
  EXPECT_TRUE(UlpError(s, es) <= kUlps || abs_s <= kAbsolute)
      << "sin " << x << ": " << UlpError(s, es) << " ulp, " << abs_s << " absolute";
  EXPECT_TRUE(UlpError(c, ec) <= kUlps || abs_c <= kAbsolute)
      << "cos " << x << ": " << UlpError(c, ec) << " ulp, " << abs_c << " absolute";
}

TEST(SinCos, WithinItsUlpBoundOfExtendedPrecision) {
  std::mt19937_64 rng(20261216);
  for (double range : {1.0, 8.0, 100.0, kRange}) {
    std::uniform_real_distribution<double> angle(-range, range);
    for (int i = 0; i < 200'000; ++i) ExpectAccurate(angle(rng));
  }
}

TEST(SinCos, AccurateAtTheZerosAndQuadrantBoundaries) {
  // the doubles nearest k pi/2 and k pi/4, where the reduction cancels or the quadrant changes
  for (int k = -1024; k <= 1024; ++k) {
    const double x = k * (std::numbers::pi / 2);
    for (double y :
         {x, std::nextafter(x, -INFINITY), std::nextafter(x, INFINITY), k * (std::numbers::pi / 4)})
      if (std::abs(y) <= kRange) ExpectAccurate(y);
  }
  double s, c;
  SinCos(0.0, &s, &c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  SinCos(std::numbers::pi / 6, &s, &c);
  // pi/6 rounded moves sin and cos by less than 1e-17; the values within an ulp (2.2e-16 at
  // 0.87, counting sqrt(3) / 2's own rounding)
  EXPECT_NEAR(s, 0.5, 1.2e-16);
  EXPECT_NEAR(c, std::sqrt(3.0) / 2, 2.3e-16);
}

TEST(SinCos, OddSineEvenCosineAndPythagorasOnTheSameBits) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-kRange, kRange);
  for (int i = 0; i < 100'000; ++i) {
    const double x = angle(rng);
    double s, c, sm, cm;
    SinCos(x, &s, &c);
    SinCos(-x, &sm, &cm);
    ASSERT_EQ(sm, -s) << x;
    ASSERT_EQ(cm, c) << x;
    // two products and a sum of values within 0.8 ulp: within 4 ulps of 1
    ASSERT_NEAR(s * s + c * c, 1.0, 4 * std::numeric_limits<double>::epsilon()) << x;
  }
}

TEST(SinCos, OutsideItsRangeAndNotFiniteAsTheStandardLibrary) {
  for (double x : {kRange * 1.0001, -1e6, 1e300}) {
    double s, c;
    SinCos(x, &s, &c);
    EXPECT_EQ(s, std::sin(x)) << x;
    EXPECT_EQ(c, std::cos(x)) << x;
  }
  for (double x : {INFINITY, -INFINITY, NAN}) {
    double s, c;
    SinCos(x, &s, &c);
    EXPECT_TRUE(std::isnan(s) && std::isnan(c)) << x;
  }
}

}  // namespace
}  // namespace salto::detail
