// Rigid bodies of an interval of the flight: a driven segment with the segments welded below
// it (a composite), and a composite swung by one coordinate from a parent fixed in B, whose
// mass sums are trigonometric polynomials in that angle, fitted exactly once per interval.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <span>
#include <vector>

#include "detail/inertia_terms.hpp"
#include "detail/sincos.hpp"
#include "salto/body.hpp"
#include "salto/mass_properties.hpp"
#include "salto/motion.hpp"

namespace salto::detail {

/// 1, cos q, sin q, cos 2q, sin 2q from cos q and sin q: the basis of the fitted polynomials.
inline Eigen::Matrix<double, 5, 1> TrigBasis(double c, double s) {
  return {1, c, s, c * c - s * s, 2 * s * c};
}

/// Five equally spaced angles determine a trigonometric polynomial of degree 2 exactly: its
/// coefficients are the sum over the angles of the values there times these weights (the
/// discrete Fourier transform), given cos and sin of the angle.
inline Eigen::Matrix<double, 1, 5> FitWeights(double c, double s) {
  return (TrigBasis(c, s).array() * Eigen::Array<double, 5, 1>(0.2, 0.4, 0.4, 0.4, 0.4))
      .transpose();
}

/// The cosine and sine of a fitting angle.
struct FitAngle {
  double c, s;
};
/// The five angles 2 pi j / 5 (exact values rounded: cos 72 deg = (sqrt 5 - 1) / 4, sin 72 deg
/// = sqrt(10 + 2 sqrt 5) / 4, cos 144 deg = -(sqrt 5 + 1) / 4, sin 144 deg = sqrt(10 - 2 sqrt 5)
/// / 4), so that no fit calls sin and cos; the fits need nothing of the angles but these.
inline constexpr double kCos72 = 0.30901699437494745, kSin72 = 0.9510565162951535;
inline constexpr double kCos144 = -0.8090169943749475, kSin144 = 0.5877852522924731;
inline constexpr FitAngle kFitAngles[5] = {
    {1, 0}, {kCos72, kSin72}, {kCos144, kSin144}, {kCos144, -kSin144}, {kCos72, -kSin72}};

/// TrigBasis at up to kMax angles, a structure of arrays whose loops vectorise.
template <int kMax>
struct TrigBasisBatch {
  double c[kMax], s[kMax], c2[kMax], s2[kMax];
  /// of the n angles u[i], rad
  TrigBasisBatch(const double* u, int n) {
    detail::SinCos(u, n, s, c);
    for (int i = 0; i < n; ++i) {
      c2[i] = c[i] * c[i] - s[i] * s[i];
      s2[i] = 2 * s[i] * c[i];
    }
  }
  /// row r of the fitted polynomials T (columns as TrigBasis) at angle i
  template <class Fit>
  double At(const Fit& T, int r, int i) const {
    return T(r, 0) + T(r, 1) * c[i] + T(r, 2) * s[i] + T(r, 3) * c2[i] + T(r, 4) * s2[i];
  }
};

/// A driven segment (one whose own joint moves in the interval) with the segments welded below
/// it for the interval, as one rigid body in the segment's frame S.
struct Composite {
  int segment = 0;
  double mass = 0;                                     ///< kg
  Eigen::Vector3d p_SoCm_S = Eigen::Vector3d::Zero();  ///< m
  Eigen::Matrix3d I_Cm_S = Eigen::Matrix3d::Zero();    ///< kg m^2, about its CoM
};

/// Adds composite c, posed and moving as its segment is in ws, to *sums.
inline void AddComposite(const Workspace& ws, const Composite& c, MassSums* sums) {
  const int r = c.segment;
  const Eigen::Vector3d r_SoCm_B = ws.R_BS[r] * c.p_SoCm_S;
  sums->AddBody(c.mass, ws.R_BS[r] * c.I_Cm_S * ws.R_BS[r].transpose(), ws.p_BoSo_B[r] + r_SoCm_B,
                ws.v_BoSo_B[r] + ws.w_BS_B[r].cross(r_SoCm_B), ws.w_BS_B[r]);
}

/// The mass sums of the swung bodies, rows as SwungBody::terms: first (3), second xx, yy, zz,
/// xy, xz, yz (6), linear (3), angular (3); momenta at the bodies' rates.
using SwungTerms = Eigen::Matrix<double, 15, 1>;

/// A composite swung by one coordinate q from a parent fixed in B: its terms of the mass sums
/// about the fixed point are trigonometric polynomials of degree 2 in q (a rotation enters its
/// inertia twice), times qdot for the momenta.
struct SwungBody {
  int coordinate = 0;
  double mass = 0;  ///< kg
  /// Coefficients of 1, cos q, sin q, cos 2q, sin 2q (columns) of the rows of SwungTerms, the
  /// momenta's per unit rate; one matrix, so that Eigen vectorises the sum.
  Eigen::Matrix<double, 15, 5> terms;

  /// Adds the terms at angle q (cos q, sin q given) and rate qdot (rad/s) to *sum.
  void AddAt(double c, double s, double qdot, SwungTerms* sum) const {
    const SwungTerms v = terms * TrigBasis(c, s);
    sum->head<9>() += v.head<9>();
    sum->tail<6>() += qdot * v.tail<6>();
  }
};

/// The fit of composite c swung by `coordinate` (a coordinate of c's own joint, the only one
/// moving, with c's parent fixed in B), from the interval's pose in *ws (restored on return) and
/// the fixed part's sums (for their reference point).
SwungBody Swing(const BodyModel& model, const Composite& c, int coordinate, const MassSums& fixed,
                Workspace* ws);

/// The swung bodies of an interval.
struct SwungBodies {
  std::vector<SwungBody> bodies;
  double mass = 0;  ///< kg, of all of them

  void Clear() {
    bodies.clear();
    mass = 0;
  }
  void Add(SwungBody b) {
    mass += b.mass;
    bodies.push_back(std::move(b));
  }
  /// Adds the bodies' summed terms v (and their mass) to *sums.
  void AddTo(const SwungTerms& v, MassSums* sums) const {
    sums->mass += mass;
    sums->first += v.head<3>();
    Eigen::Matrix3d S;
    S << v[3], v[6], v[7], v[6], v[4], v[8], v[7], v[8], v[5];
    sums->second += S;
    sums->linear += v.segment<3>(9);
    sums->angular += v.segment<3>(12);
  }
};

}  // namespace salto::detail
