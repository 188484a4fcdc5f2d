#include "detail/cubic_spline.hpp"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cassert>

namespace salto {
namespace {

// Slopes m_i of the C2 cubic through (t_i, y_i): continuity of the second derivative at the
// interior knots, and not-a-knot (continuous third derivative at t_1 and t_{n-2}) at the ends;
// natural ends (zero second derivative) when n < 4. The system is tridiagonal.
std::vector<double> SplineSlopes(const std::vector<double>& t, const std::vector<double>& y) {
  const int n = static_cast<int>(t.size());
  std::vector<double> h(n - 1), d(n - 1);
  for (int i = 0; i + 1 < n; ++i) {
    h[i] = t[i + 1] - t[i];
    d[i] = (y[i + 1] - y[i]) / h[i];
  }
  if (n == 2) return {d[0], d[0]};
  Eigen::SparseMatrix<double> A(n, n);
  Eigen::VectorXd b(n);
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 1; i + 1 < n; ++i) {
    entries.emplace_back(i, i - 1, h[i]);
    entries.emplace_back(i, i, 2 * (h[i - 1] + h[i]));
    entries.emplace_back(i, i + 1, h[i - 1]);
    b(i) = 3 * (h[i] * d[i - 1] + h[i - 1] * d[i]);
  }
  if (n >= 4) {
    const double s0 = h[0] + h[1];
    entries.emplace_back(0, 0, h[1]);
    entries.emplace_back(0, 1, s0);
    b(0) = ((h[0] + 2 * s0) * h[1] * d[0] + h[0] * h[0] * d[1]) / s0;
    const double a = h[n - 3], c = h[n - 2], s1 = a + c;
    entries.emplace_back(n - 1, n - 2, s1);
    entries.emplace_back(n - 1, n - 1, a);
    b(n - 1) = (c * c * d[n - 3] + (2 * s1 + c) * a * d[n - 2]) / s1;
  } else {
    entries.emplace_back(0, 0, 2.0);
    entries.emplace_back(0, 1, 1.0);
    b(0) = 3 * d[0];
    entries.emplace_back(n - 1, n - 2, 1.0);
    entries.emplace_back(n - 1, n - 1, 2.0);
    b(n - 1) = 3 * d[n - 2];
  }
  A.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(A);
  assert(lu.info() == Eigen::Success);
  const Eigen::VectorXd m = lu.solve(b);
  return {m.data(), m.data() + n};
}

}  // namespace

CubicSpline::CubicSpline(std::vector<double> t, std::vector<double> y)
    : t_front_(t.front()),
      t_back_(t.back()),
      y_front_(y.front()),
      y_back_(y.back()),
      t_(t),
      y_(y),
      m_(SplineSlopes(t, y)),
      hermite_(std::move(t), std::move(y), std::vector<double>(m_)) {
  assert(t_.size() == y_.size() && t_.size() >= 2);
}

CubicPiece CubicSpline::PieceAt(double t) const {
  CubicPiece p;
  if (t < t_front_ || t > t_back_) {
    p.t0 = t;
    p.c0 = t < t_front_ ? y_front_ : y_back_;
    return p;
  }
  // the interval [t_k, t_k+1] holding t, and its Hermite cubic in powers of tau = t - t_k
  const size_t k =
      std::min<size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin(), t_.size() - 1) - 1;
  const double h = t_[k + 1] - t_[k], d = (y_[k + 1] - y_[k]) / h;
  p.t0 = t_[k];
  p.c0 = y_[k];
  p.c1 = m_[k];
  p.c2 = (3 * d - 2 * m_[k] - m_[k + 1]) / h;
  p.c3 = (m_[k] + m_[k + 1] - 2 * d) / (h * h);
  return p;
}

void CubicSpline::Evaluate(double t, bool inside, double* y, double* dydt) const {
  if (t == t_front_ || t == t_back_) {
    *y = t == t_front_ ? y_front_ : y_back_;
    *dydt = inside ? hermite_.prime(t) : 0;
  } else if (t < t_front_) {
    *y = y_front_;
    *dydt = 0;
  } else if (t > t_back_) {
    *y = y_back_;
    *dydt = 0;
  } else {
    *y = hermite_(t);
    *dydt = hermite_.prime(t);
  }
}

}  // namespace salto
