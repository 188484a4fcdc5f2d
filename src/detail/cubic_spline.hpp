// C2 cubic spline through measured angles, with exact derivative. Boost.Math's cubic_hermite
// evaluates it; the slopes that make it C2 (not-a-knot ends) are solved here with Eigen, since
// Boost 1.74 ships no C2 interpolant for non-uniform abscissae.
#pragma once

#include <boost/math/interpolators/cubic_hermite.hpp>
#include <vector>

#include "salto/motion.hpp"

namespace salto {

class CubicSpline {
 public:
  /// t strictly increasing, t.size() == y.size() >= 2 (asserted; validated by the caller).
  CubicSpline(std::vector<double> t, std::vector<double> y);
  double t_front() const { return t_front_; }
  double t_back() const { return t_back_; }
  /// Value and derivative at t; outside [t_front, t_back] the end value with zero derivative.
  /// At the ends the derivative is the one-sided limit from the inside when `inside` is true.
  void Evaluate(double t, bool inside, double* y, double* dydt) const;
  /// The cubic between the two knots around t (the last interval at t_back; outside
  /// [t_front, t_back] the end value, constant).
  CubicPiece PieceAt(double t) const;

 private:
  double t_front_, t_back_, y_front_, y_back_;
  std::vector<double> t_, y_, m_;  // the knots, values and slopes, for PieceAt
  boost::math::interpolators::cubic_hermite<std::vector<double>> hermite_;
};

}  // namespace salto
