#include "detail/common_angle.hpp"

#include <cmath>
#include <limits>

namespace salto::detail {

bool CommonAngle::Alike(const MovePiece& a, const MovePiece& b) {
  const double span = b.to - b.from, span0 = a.to - a.from;
  const double sigma = span * span0 < 0 ? -1.0 : 1.0;
  return b.SameTiming(a) && std::abs(span - sigma * span0) <=
                                4 * std::numeric_limits<double>::epsilon() * std::abs(span0);
}

std::optional<CommonAngle> CommonAngle::Fit(const SwungBodies& swung,
                                            std::span<const MovePiece* const> moves,
                                            const MassSums& fixed,
                                            std::vector<std::array<double, 3>>* scratch) {
  if (moves.empty()) return std::nullopt;
  // each swung coordinate's move: cos and sin of its start, its sign against the first
  std::vector<std::array<double, 3>>& from_sign = *scratch;
  from_sign.clear();
  const MovePiece* first = moves.front();
  for (const MovePiece* piece : moves) {
    if (!Alike(*first, *piece)) return std::nullopt;
    const double sigma = (piece->to - piece->from) * (first->to - first->from) < 0 ? -1.0 : 1.0;
    from_sign.push_back({std::cos(piece->from), std::sin(piece->from), sigma});
  }
  CommonAngle fit;
  fit.u = *first;
  fit.u.from = 0;
  fit.u.to = first->to - first->from;
  fit.terms.setZero();
  // five equally spaced u at unit rate, as in Swing; q_i = from_i + sigma_i u by the addition
  // theorems
  for (const auto& [c, s] : kFitAngles) {
    SwungTerms terms = SwungTerms::Zero();
    for (size_t i = 0; i < swung.bodies.size(); ++i) {
      const auto [cos_from, sin_from, sigma] = from_sign[i];
      swung.bodies[i].AddAt(cos_from * c - sigma * sin_from * s,
                            sin_from * c + sigma * cos_from * s, sigma, &terms);
    }
    MassSums sums = fixed;
    swung.AddTo(terms, &sums);
    const MassProperties mp = sums.Finish();
    const Eigen::Matrix3d& I = mp.I_Cm_B;
    Eigen::Matrix<double, 9, 1> v;
    v << I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2), mp.A_B;
    fit.terms += v * FitWeights(c, s);
  }
  return fit;
}

}  // namespace salto::detail
