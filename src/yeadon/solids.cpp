#include "salto/yeadon/solids.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace salto::yeadon {
namespace {

constexpr double kPi = std::numbers::pi;

// A function of u in [0, 1] that is linear: `at0` at u = 0, `at1` at u = 1.
struct Linear {
  double at0, at1;
};

// The integral over u in [0, 1] of the product of n linear functions, exactly. In Bernstein form
// f_i = a_i (1 - u) + b_i u, the product is the sum over subsets K of {1..n} of
// prod_{i in K} b_i prod_{i not in K} a_i (1 - u)^(n - |K|) u^|K|, and the integral of
// (1 - u)^(n - s) u^s is 1 / ((n + 1) C(n, s)). With every a_i, b_i >= 0 (radii, half-lengths
// and u itself) all terms are >= 0: the sum has no cancellation.
template <size_t n>
double ProductIntegral(const std::array<Linear, n>& f) {
  static_assert(n >= 1 && n <= 8);
  std::array<double, n + 1> by_size{};  // sum of the products over subsets of each size
  for (unsigned subset = 0; subset < (1u << n); ++subset) {
    double product = 1;
    int size = 0;
    for (size_t i = 0; i < n; ++i) {
      if (subset & (1u << i)) {
        product *= f[i].at1;
        ++size;
      } else {
        product *= f[i].at0;
      }
    }
    by_size[size] += product;
  }
  double sum = 0, binomial = 1;  // C(n, s)
  for (size_t s = 0; s <= n; ++s) {
    sum += by_size[s] / binomial;
    binomial = binomial * static_cast<double>(n - s) / static_cast<double>(s + 1);
  }
  return sum / static_cast<double>(n + 1);
}

bool FiniteNonNegative(double x) { return std::isfinite(x) && x >= 0; }

}  // namespace

// The solid is swept by the stadium of half-length t(u) and radius r(u), u = z / h, both linear
// in u. At height z its cross-section (a rectangle 2t x 2r with two half discs of radius r) has
//   area                 A  = 4 r t + pi r^2,
//   int x^2 dA           Jx = 4 r t^3 / 3 + pi r^2 t^2 + 8 r^3 t / 3 + pi r^4 / 4,
//   int y^2 dA           Jy = 4 t r^3 / 3 + pi r^4 / 4,
// (the rectangle's own second moment about the x axis is 2t (2r)^3 / 12 = 4 t r^3 / 3; the
// yeadon package writes 4 r t^3 / 3 there, docs/bodies-yeadon.md). Integrating over z = h u:
//   V = h int A du,  int z dV = h^2 int u A du,  int z^2 dV = h^3 int u^2 A du,
//   int x^2 dV = h int Jx du,  int y^2 dV = h int Jy du,
// each integrand a product of linear functions of u (ProductIntegral). By the symmetry of every
// cross-section about x = 0 and y = 0 the centroid is on the z axis and F's axes are principal.
SolidInertia StadiumSolidInertia(const StadiumSolid& solid) {
  const Stadium& b = solid.bottom;
  const Stadium& t = solid.top;
  const double h = solid.height;
  if (!FiniteNonNegative(b.r) || !FiniteNonNegative(b.t) || !FiniteNonNegative(t.r) ||
      !FiniteNonNegative(t.t))
    throw std::invalid_argument("stadium solid: r and t must be finite and >= 0");
  if (!(std::isfinite(h) && h > 0))
    throw std::invalid_argument("stadium solid: height must be finite and > 0");
  if (!(b.r > 0 || t.r > 0))
    throw std::invalid_argument("stadium solid: r = 0 at both ends leaves no volume");

  const Linear r{b.r, t.r}, tt{b.t, t.t}, u{0, 1};
  const double area = 4 * ProductIntegral<2>({r, tt}) + kPi * ProductIntegral<2>({r, r});
  const double area_u = 4 * ProductIntegral<3>({r, tt, u}) + kPi * ProductIntegral<3>({r, r, u});
  const double area_uu =
      4 * ProductIntegral<4>({r, tt, u, u}) + kPi * ProductIntegral<4>({r, r, u, u});
  const double rttt = ProductIntegral<4>({r, tt, tt, tt});
  const double rrtt = ProductIntegral<4>({r, r, tt, tt});
  const double rrrt = ProductIntegral<4>({r, r, r, tt});
  const double rrrr = ProductIntegral<4>({r, r, r, r});

  SolidInertia out;
  out.volume = h * area;
  const double zc = h * area_u / area;
  out.p_FoCm_F = Eigen::Vector3d(0, 0, zc);
  const double xx = h * (4 * rttt / 3 + kPi * rrtt + 8 * rrrt / 3 + kPi * rrrr / 4);  // int x^2
  const double yy = h * (4 * rrrt / 3 + kPi * rrrr / 4);                              // int y^2
  const double zz = h * h * h * area_uu - zc * (h * h * area_u);  // int (z - zc)^2 dV
  out.I_Cm_F_per_density.diagonal() << yy + zz, xx + zz, xx + yy;
  return out;
}

// The half (z >= 0) of the ellipsoid with semi-axes r, r, h: V = 2 pi r^2 h / 3; from the full
// ellipsoid, int x^2 dV = V r^2 / 5 and int z^2 dV = V h^2 / 5 about F's origin (the centre of
// the base); the centroid is at z = 3 h / 8, so int (z - zc)^2 dV = V h^2 (1/5 - 9/64)
// = 19 V h^2 / 320.
SolidInertia SemiEllipsoidInertia(const SemiEllipsoid& solid) {
  const double r = solid.r, h = solid.height;
  if (!(std::isfinite(r) && r > 0))
    throw std::invalid_argument("semi-ellipsoid: r must be finite and > 0");
  if (!(std::isfinite(h) && h > 0))
    throw std::invalid_argument("semi-ellipsoid: height must be finite and > 0");
  SolidInertia out;
  out.volume = 2 * kPi * r * r * h / 3;
  out.p_FoCm_F = Eigen::Vector3d(0, 0, 3 * h / 8);
  const double xx = out.volume * r * r / 5;         // int x^2 dV = int y^2 dV
  const double zz = out.volume * h * h * 19 / 320;  // int (z - zc)^2 dV
  out.I_Cm_F_per_density.diagonal() << xx + zz, xx + zz, 2 * xx;
  return out;
}

SolidInertia ShapeInertia(const std::variant<StadiumSolid, SemiEllipsoid>& shape) {
  if (const auto* stadium = std::get_if<StadiumSolid>(&shape)) return StadiumSolidInertia(*stadium);
  return SemiEllipsoidInertia(std::get<SemiEllipsoid>(shape));
}

SolidMassProperties MassPropertiesInSegment(const PlacedSolid& solid) {
  if (!FiniteNonNegative(solid.density))
    throw std::invalid_argument("solid " + solid.name + ": density must be finite and >= 0");
  if (!solid.R_SF.allFinite() || !solid.p_SoFo_S.allFinite())
    throw std::invalid_argument("solid " + solid.name + ": placement must be finite");
  const SolidInertia own = ShapeInertia(solid.shape);
  SolidMassProperties out;
  out.mass = solid.density * own.volume;
  out.p_SoCm_S = solid.p_SoFo_S + solid.R_SF * own.p_FoCm_F;
  out.I_Cm_S = solid.R_SF * (solid.density * own.I_Cm_F_per_density) * solid.R_SF.transpose();
  return out;
}

}  // namespace salto::yeadon
