// The fastest evaluation path of a move: every moving limb on one common angle.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <span>
#include <vector>

#include "detail/inertia_terms.hpp"
#include "detail/swung_bodies.hpp"
#include "salto/mass_properties.hpp"
#include "salto/motion.hpp"

namespace salto::detail {

/// Every moving coordinate of the interval swings one body, with moves of the same timing and
/// profile whose spans agree up to sign: q_i(t) = q_i(start of move) + sigma_i u(t). Then the
/// whole body's I about its CoM and A / u' are trigonometric polynomials of degree 2 in u (its
/// CoM terms are products of two of degree 1), fitted once per interval, and an evaluation is
/// one sine and cosine, a 9x5 matrix-vector product and a 3x3 inverse (the one-armed diver;
/// both arms swung as mirror images).
struct CommonAngle {
  MovePiece u;  ///< the move of u, from 0 to its span
  /// Columns: coefficients of 1, cos u, sin u, cos 2u, sin 2u; rows: I_Cm_B (kg m^2) xx, yy, zz,
  /// xy, xz, yz, then A_B / u' (kg m^2) x, y, z. One matrix, so that Eigen vectorises the sum.
  Eigen::Matrix<double, 9, 5> terms;

  /// True when moves a and b, each swinging a limb, can share one common angle: the same
  /// timing and profile, spans equal up to sign (to rounding: spans written in degrees differ
  /// in their last bits once converted).
  static bool Alike(const MovePiece& a, const MovePiece& b);

  /// The fit when the swung bodies' moves (moves[k] of swung.bodies[k]) allow it, with `fixed`
  /// the sums of the rest of the body; otherwise nullopt. *scratch: per-limb starts, kept by
  /// the caller so that fitting allocates nothing once sized.
  static std::optional<CommonAngle> Fit(const SwungBodies& swung,
                                        std::span<const MovePiece* const> moves,
                                        const MassSums& fixed,
                                        std::vector<std::array<double, 3>>* scratch);

  /// The inertia terms at the n <= kInertiaBatch times t[i] (s) into *out[i], for the state's scale
  /// l_ref (kg m^2/s): a structure of arrays, one loop per step of the formula, so that the
  /// loops vectorise.
  void Evaluate(const double* t, int n, double l_ref, InertiaTerms* const* out) const {
    double q[kInertiaBatch], qdot[kInertiaBatch];
    u.Evaluate(t, n, q, qdot);
    const TrigBasisBatch<kInertiaBatch> basis(q, n);
    // rows of terms at each time: I_Cm_B xx, yy, zz, xy, xz, yz, A_B / u'
    double v[9][kInertiaBatch];
    for (int r = 0; r < 9; ++r)
      for (int i = 0; i < n; ++i) v[r][i] = basis.At(terms, r, i);
    double A[3][kInertiaBatch];
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < n; ++i) A[k][i] = qdot[i] * v[6 + k][i];
    StoreInertiaTerms(v, A, n, l_ref, out);
  }
};

}  // namespace salto::detail
