// Yeadon's solids in closed form (salto/yeadon/solids.hpp) against numerical quadrature of each
// solid's own volume, and against textbook special cases.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include "salto/yeadon/solids.hpp"

namespace salto::yeadon {
namespace {

constexpr double kPi = std::numbers::pi;
// The closed forms are sums of positive terms (relative rounding ~1e-16); the quadrature below is
// converged to ~1e-15 relative: they must agree far below 1e-12 of the solid's own scale (its
// volume, its size for the centroid, its largest moment for every inertia component).
constexpr double kQuadratureTolerance = 1e-12;
// Textbook formulas and the closed forms evaluate the same polynomials in another order.
constexpr double kAnalyticTolerance = 1e-14;
// Quadrature: Boost's 15-point Gauss-Kronrod rule on each interval and its error estimate,
// bisecting until each piece's estimate is below an absolute tolerance. (Boost's own adaptive
// driver measures its tolerance relative to the integral, which never converges for integrals
// that vanish by symmetry, such as int x y dV, and halves it at every bisection, which near the
// edge of a cap, where the chord goes as sqrt(distance) and the error only as width^1.5, calls
// for ~100 levels.) The edge of a cap is met after ~30 bisections, each leaving one smooth piece,
// so the total error stays below ~60 times the tolerance of a piece.
constexpr int kMaxDepth = 60;
// The tolerance of one piece, relative to the integral's natural scale (the bounding box's
// volume times its largest extent to the power of the integrand's degree): the sum over the
// pieces of the nested integrals stays near 1e-14 of that scale.
constexpr double kPieceRtol = 1e-16;

using Gk15 = boost::math::quadrature::gauss_kronrod<double, 15>;

double Adaptive(const std::function<double(double)>& f, double a, double b, double abs_tol,
                int depth) {
  double error = 0;
  const double estimate = Gk15::integrate(f, a, b, 0, 0, &error);
  error *= 0.5 * (b - a);  // Boost reports the unrefined rule's error on [-1, 1]
  // below a few roundings of the estimate the error estimate is noise: bisecting cannot help
  if (error <= abs_tol || error <= 4e-16 * std::abs(estimate) || depth == 0) return estimate;
  const double mid = 0.5 * (a + b);
  return Adaptive(f, a, mid, abs_tol, depth - 1) + Adaptive(f, mid, b, abs_tol, depth - 1);
}

double Integrate(const std::function<double(double)>& f, double a, double b, double abs_tol) {
  if (!(b > a)) return 0;
  return Adaptive(f, a, b, abs_tol, kMaxDepth);
}

// One Gauss-Kronrod rule, exact for the polynomials in y integrated here (degree <= 2).
double IntegratePolynomial(const std::function<double(double)>& f, double a, double b) {
  if (!(b > a)) return 0;
  return Gk15::integrate(f, a, b, 0, 0);
}

// The raw moments of a region of uniform density 1: int g dV for g = 1, x, y, z, x^2, y^2, z^2,
// xy, xz, yz (degrees 0, 1, 1, 1, 2, ...).
struct Moments {
  std::array<double, 10> m{};
};
using Integrand = std::function<double(double, double, double)>;
const std::array<Integrand, 10> kIntegrands = {
    [](double, double, double) { return 1.0; },
    [](double x, double, double) { return x; },
    [](double, double y, double) { return y; },
    [](double, double, double z) { return z; },
    [](double x, double, double) { return x * x; },
    [](double, double y, double) { return y * y; },
    [](double, double, double z) { return z * z; },
    [](double x, double y, double) { return x * y; },
    [](double x, double, double z) { return x * z; },
    [](double, double y, double z) { return y * z; },
};
constexpr std::array<int, 10> kDegree = {0, 1, 1, 1, 2, 2, 2, 2, 2, 2};

// A region z in [0, h], x in the pieces [x_k, x_k+1] of `x_breaks(z)`, |y| <= y_half(z, x),
// inside a box of half-widths (x_half, y_half_max) and height h.
Moments Quadrature(double h, double x_half, double y_half_max,
                   const std::function<std::vector<double>(double)>& x_breaks,
                   const std::function<double(double, double)>& y_half) {
  const double box = 4 * x_half * y_half_max * h;
  const double extent = std::max({x_half, y_half_max, h});
  Moments out;
  for (size_t k = 0; k < kIntegrands.size(); ++k) {
    const Integrand& g = kIntegrands[k];
    const double tol = kPieceRtol * box * std::pow(extent, kDegree[k]);
    out.m[k] = Integrate(
        [&](double z) {
          const std::vector<double> xs = x_breaks(z);
          double sum = 0;
          for (size_t i = 0; i + 1 < xs.size(); ++i)
            sum += Integrate(
                [&](double x) {
                  const double Y = y_half(z, x);
                  return IntegratePolynomial([&](double y) { return g(x, y, z); }, -Y, Y);
                },
                xs[i], xs[i + 1], tol / h);
          return sum;
        },
        0, h, tol);
  }
  return out;
}

// The stadium solid's own volume: at height z a rectangle |x| <= t, |y| <= r and two half discs
// of radius r centred at x = +-t; split at the cap junctions x = +-t.
Moments StadiumQuadrature(const StadiumSolid& s) {
  const double h = s.height;
  auto r = [&](double z) { return s.bottom.r + (s.top.r - s.bottom.r) * z / h; };
  auto t = [&](double z) { return s.bottom.t + (s.top.t - s.bottom.t) * z / h; };
  const double x_half = std::max(s.bottom.r + s.bottom.t, s.top.r + s.top.t);
  const double y_half_max = std::max(s.bottom.r, s.top.r);
  return Quadrature(
      h, x_half, y_half_max,
      [&](double z) {
        const double rz = r(z), tz = t(z);
        return std::vector<double>{-tz - rz, -tz, tz, tz + rz};
      },
      [&](double z, double x) {
        const double rz = r(z), tz = t(z), out = std::abs(x) - tz;
        return out <= 0 ? rz : std::sqrt(std::max(0.0, rz * rz - out * out));
      });
}

// The semi-ellipsoid's own volume: at height z a disc of radius r sqrt(1 - z^2 / h^2).
Moments SemiEllipsoidQuadrature(const SemiEllipsoid& s) {
  auto rho = [&](double z) {
    return s.r * std::sqrt(std::max(0.0, 1 - z * z / (s.height * s.height)));
  };
  return Quadrature(
      s.height, s.r, s.r,
      [&](double z) {
        return std::vector<double>{-rho(z), rho(z)};
      },
      [&](double z, double x) { return std::sqrt(std::max(0.0, rho(z) * rho(z) - x * x)); });
}

// Volume, centroid and inertia about the centroid from raw moments.
SolidInertia FromMoments(const Moments& mo) {
  const auto& m = mo.m;
  SolidInertia out;
  out.volume = m[0];
  const Eigen::Vector3d c(m[1] / m[0], m[2] / m[0], m[3] / m[0]);
  out.p_FoCm_F = c;
  // second moments about the centroid: S = int (p - c)(p - c)^T dV
  Eigen::Matrix3d S;
  S << m[4], m[7], m[8], m[7], m[5], m[9], m[8], m[9], m[6];
  S -= m[0] * c * c.transpose();
  out.I_Cm_F_per_density = S.trace() * Eigen::Matrix3d::Identity() - S;
  return out;
}

void ExpectAgree(const SolidInertia& expected, const SolidInertia& actual, double size,
                 double tolerance, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_NEAR(actual.volume, expected.volume, tolerance * expected.volume);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(actual.p_FoCm_F(i), expected.p_FoCm_F(i), tolerance * size) << "centroid " << i;
  const double scale = expected.I_Cm_F_per_density.diagonal().maxCoeff();
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j)
      EXPECT_NEAR(actual.I_Cm_F_per_density(i, j), expected.I_Cm_F_per_density(i, j),
                  tolerance * scale)
          << "inertia " << i << j;
}

std::string Describe(const StadiumSolid& s) {
  return "r0 " + std::to_string(s.bottom.r) + " t0 " + std::to_string(s.bottom.t) + " r1 " +
         std::to_string(s.top.r) + " t1 " + std::to_string(s.top.t) + " h " +
         std::to_string(s.height);
}

double Size(const StadiumSolid& s) {
  return std::max({s.height, s.bottom.r + s.bottom.t, s.top.r + s.top.t});
}

// ---------------------------------------------------------------------------------------------
// against quadrature

TEST(YeadonSolids, StadiumSolidsOfEveryKindMatchQuadratureOfTheirVolume) {
  const std::vector<StadiumSolid> kinds = {
      {{0.10, 0.05}, {0.08, 0.07}, 0.20},  // stadium to stadium, r shrinking, t growing
      {{0.06, 0.00}, {0.09, 0.00}, 0.30},  // truncated cone (disc ends)
      {{0.05, 0.00}, {0.07, 0.04}, 0.15},  // disc to stadium
      {{0.07, 0.06}, {0.04, 0.00}, 0.10},  // stadium to disc
      {{0.05, 0.02}, {0.05, 0.02}, 0.25},  // prism
      {{0.08, 0.00}, {0.00, 0.00}, 0.12},  // cone to a point
      {{0.00, 0.09}, {0.06, 0.03}, 0.08},  // from a ridge (r = 0) to a stadium
      {{0.05, 0.10}, {0.00, 0.10}, 0.05},  // to a ridge
  };
  for (const StadiumSolid& s : kinds)
    ExpectAgree(FromMoments(StadiumQuadrature(s)), StadiumSolidInertia(s), Size(s),
                kQuadratureTolerance, Describe(s));
}

TEST(YeadonSolids, RandomStadiumSolidsMatchQuadratureOfTheirVolume) {
  std::mt19937_64 rng(19900101);
  std::uniform_real_distribution<double> radius(0.005, 0.2), half(0.0, 0.2), height(0.01, 0.6);
  std::uniform_int_distribution<int> kind(0, 5);
  for (int n = 0; n < 40; ++n) {
    StadiumSolid s{{radius(rng), half(rng)}, {radius(rng), half(rng)}, height(rng)};
    switch (kind(rng)) {  // some degenerate ends among the general ones
      case 0:
        s.bottom.t = 0;
        break;
      case 1:
        s.top.t = 0;
        break;
      case 2:
        s.bottom.t = s.top.t = 0;
        break;
      case 3:
        s.top.r = 0;
        break;
      default:
        break;
    }
    ExpectAgree(FromMoments(StadiumQuadrature(s)), StadiumSolidInertia(s), Size(s),
                kQuadratureTolerance, Describe(s));
  }
}

TEST(YeadonSolids, SemiEllipsoidsMatchQuadratureOfTheirVolume) {
  std::mt19937_64 rng(74);
  std::uniform_real_distribution<double> length(0.02, 0.3);
  std::vector<SemiEllipsoid> solids = {{0.09, 0.11}, {0.1, 0.1}, {0.2, 0.03}, {0.03, 0.25}};
  for (int n = 0; n < 6; ++n) solids.push_back({length(rng), length(rng)});
  for (const SemiEllipsoid& s : solids)
    ExpectAgree(FromMoments(SemiEllipsoidQuadrature(s)), SemiEllipsoidInertia(s),
                std::max(s.r, s.height), kQuadratureTolerance,
                "r " + std::to_string(s.r) + " h " + std::to_string(s.height));
}

// ---------------------------------------------------------------------------------------------
// textbook cases

TEST(YeadonSolids, CylinderIsTheTextbookCylinder) {
  const double R = 0.07, H = 0.4;
  const SolidInertia c = StadiumSolidInertia({{R, 0}, {R, 0}, H});
  const double V = kPi * R * R * H;
  SolidInertia expected;
  expected.volume = V;
  expected.p_FoCm_F = {0, 0, H / 2};
  expected.I_Cm_F_per_density.diagonal() << V * (3 * R * R + H * H) / 12,
      V * (3 * R * R + H * H) / 12, V * R * R / 2;
  ExpectAgree(expected, c, H, kAnalyticTolerance, "cylinder");
}

TEST(YeadonSolids, PrismWithEqualEndsIsTheCompositeOfABoxAndTwoHalfCylinders) {
  const double R = 0.06, T = 0.11, H = 0.3;
  // the cross-section by the composite-area method: the rectangle 2T x 2R, and two half discs
  // of area pi R^2 / 2 with centroids 4R / (3 pi) beyond x = +-T and own second moment
  // (pi / 8 - 8 / (9 pi)) R^4 about their centroidal axis parallel to y
  const double A = 4 * R * T + kPi * R * R;
  const double d = T + 4 * R / (3 * kPi);
  const double Jx = (2 * R) * std::pow(2 * T, 3) / 12 +
                    2 * ((kPi / 8 - 8 / (9 * kPi)) * std::pow(R, 4) + kPi * R * R / 2 * d * d);
  const double Jy = (2 * T) * std::pow(2 * R, 3) / 12 + kPi * std::pow(R, 4) / 4;
  SolidInertia expected;
  expected.volume = A * H;
  expected.p_FoCm_F = {0, 0, H / 2};
  expected.I_Cm_F_per_density.diagonal() << H * Jy + A * H * H * H / 12,
      H * Jx + A * H * H * H / 12, H * (Jx + Jy);
  ExpectAgree(expected, StadiumSolidInertia({{R, T}, {R, T}, H}), H, kAnalyticTolerance, "prism");
}

TEST(YeadonSolids, ConeToAPointIsTheTextbookCone) {
  const double R = 0.08, H = 0.2;
  const double V = kPi * R * R * H / 3;
  SolidInertia expected;
  expected.volume = V;
  expected.p_FoCm_F = {0, 0, H / 4};
  expected.I_Cm_F_per_density.diagonal() << V * (3 * R * R / 20 + 3 * H * H / 80),
      V * (3 * R * R / 20 + 3 * H * H / 80), 3 * V * R * R / 10;
  ExpectAgree(expected, StadiumSolidInertia({{R, 0}, {0, 0}, H}), H, kAnalyticTolerance, "cone");
}

TEST(YeadonSolids, HemisphereIsTheTextbookHemisphere) {
  const double R = 0.1;
  const double V = 2 * kPi * R * R * R / 3;
  SolidInertia expected;
  expected.volume = V;
  expected.p_FoCm_F = {0, 0, 3 * R / 8};
  expected.I_Cm_F_per_density.diagonal() << 83 * V * R * R / 320, 83 * V * R * R / 320,
      2 * V * R * R / 5;
  ExpectAgree(expected, SemiEllipsoidInertia({R, R}), R, kAnalyticTolerance, "hemisphere");
}

// Turning the solid end for end mirrors its centroid and keeps its moments.
TEST(YeadonSolids, UpsideDownSolidMirrorsItsCentroid) {
  const StadiumSolid s{{0.09, 0.02}, {0.05, 0.08}, 0.27};
  const SolidInertia a = StadiumSolidInertia(s);
  const SolidInertia b = StadiumSolidInertia({s.top, s.bottom, s.height});
  EXPECT_NEAR(b.volume, a.volume, kAnalyticTolerance * a.volume);
  EXPECT_NEAR(b.p_FoCm_F.z(), s.height - a.p_FoCm_F.z(), kAnalyticTolerance * s.height);
  EXPECT_LT((b.I_Cm_F_per_density - a.I_Cm_F_per_density).norm(),
            kAnalyticTolerance * a.I_Cm_F_per_density.norm());
}

// ---------------------------------------------------------------------------------------------
// placed in a segment

TEST(YeadonSolids, PlacedSolidIsTurnedAndMovedIntoItsSegment) {
  PlacedSolid solid;
  solid.name = "x0";
  solid.shape = StadiumSolid{{0.05, 0.03}, {0.04, 0.01}, 0.2};
  solid.density = 1050;
  solid.R_SF = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  solid.p_SoFo_S = {0.1, -0.02, -0.3};
  const SolidInertia own = ShapeInertia(solid.shape);
  const SolidMassProperties p = MassPropertiesInSegment(solid);
  EXPECT_DOUBLE_EQ(p.mass, 1050 * own.volume);
  EXPECT_LT((p.p_SoCm_S - (solid.p_SoFo_S + solid.R_SF * own.p_FoCm_F)).norm(), 1e-15);
  const Eigen::Matrix3d I = solid.R_SF * (1050 * own.I_Cm_F_per_density) * solid.R_SF.transpose();
  EXPECT_LT((p.I_Cm_S - I).norm(), kAnalyticTolerance * I.norm());
  // the moments about S's axes are those of the turned solid: not diagonal any more
  EXPECT_GT(std::abs(p.I_Cm_S(0, 1)), 1e-3 * I.norm());
}

TEST(YeadonSolids, RejectSolidsWithoutVolume) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(StadiumSolidInertia({{0.0, 0.1}, {0.0, 0.2}, 0.1}), std::invalid_argument);
  EXPECT_THROW(StadiumSolidInertia({{0.1, 0.1}, {0.1, 0.2}, 0.0}), std::invalid_argument);
  EXPECT_THROW(StadiumSolidInertia({{-0.1, 0.1}, {0.1, 0.2}, 0.1}), std::invalid_argument);
  EXPECT_THROW(StadiumSolidInertia({{0.1, nan}, {0.1, 0.2}, 0.1}), std::invalid_argument);
  EXPECT_THROW(SemiEllipsoidInertia({0.0, 0.1}), std::invalid_argument);
  EXPECT_THROW(SemiEllipsoidInertia({0.1, -0.1}), std::invalid_argument);
  PlacedSolid solid;
  solid.shape = SemiEllipsoid{0.1, 0.1};
  solid.density = -1;
  EXPECT_THROW(MassPropertiesInSegment(solid), std::invalid_argument);
}

}  // namespace
}  // namespace salto::yeadon
