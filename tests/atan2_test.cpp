// detail::Atan2 against std::atan2 (glibc's, correctly rounded: a reference far finer than the
// 1.3e-5 rad claimed), on the whole circle at every scale, and at its special points.
#include "detail/atan2.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace salto::detail {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Atan2Test, WithinItsAccuracyRoundTheCircleAtEveryScale) {
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  double worst = 0;
  for (double radius : {1e-300, 1e-12, 1.0, 1e12, 1e300}) {
    for (int i = 0; i < 200'000; ++i) {
      const double a = angle(rng), y = radius * std::sin(a), x = radius * std::cos(a);
      const double error = std::abs(Atan2(y, x) - std::atan2(y, x));
      worst = std::max(worst, error);
      ASSERT_LE(error, kAtan2Accuracy) << "y = " << y << ", x = " << x;
    }
  }
  // the fit's equal ripple reaches 1.22e-5: the bound is the fit's, not a loose one
  EXPECT_GT(worst, 1e-5);
}

TEST(Atan2Test, OctantBoundariesAndAxes) {
  // either side of tan(pi/8) (where an earlier form switched), of the diagonal, and the axes
  for (double z :
       {0.41421356237309503, std::nextafter(0.41421356237309503, 0.0),
        std::nextafter(0.41421356237309503, 1.0), 1.0, std::nextafter(1.0, 0.0), 0.0, 1e-300}) {
    for (double sy : {1.0, -1.0})
      for (double sx : {1.0, -1.0})
        for (bool swap : {false, true}) {
          const double y = sy * (swap ? 1.0 : z), x = sx * (swap ? z : 1.0);
          EXPECT_LE(std::abs(Atan2(y, x) - std::atan2(y, x)), kAtan2Accuracy)
              << "y = " << y << ", x = " << x;
        }
  }
}

TEST(Atan2Test, SignedZerosAndTheOriginAsStdAtan2) {
  EXPECT_EQ(Atan2(0.0, 1.0), 0.0);
  EXPECT_TRUE(std::signbit(Atan2(-0.0, 1.0)));
  EXPECT_NEAR(Atan2(0.0, -1.0), kPi, kAtan2Accuracy);
  EXPECT_NEAR(Atan2(-0.0, -1.0), -kPi, kAtan2Accuracy);
  EXPECT_NEAR(Atan2(1.0, 0.0), kPi / 2, kAtan2Accuracy);
  EXPECT_NEAR(Atan2(-1.0, 0.0), -kPi / 2, kAtan2Accuracy);
  EXPECT_EQ(Atan2(0.0, 0.0), 0.0);
  // never outside [-pi, pi], so that unwrapping against it stays exact
  for (double y : {1e-300, -1e-300}) EXPECT_LE(std::abs(Atan2(y, -1.0)), kPi);
}

}  // namespace
}  // namespace salto::detail
