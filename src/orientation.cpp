#include "salto/orientation.hpp"

#include <cmath>
#include <numbers>

namespace salto {

Eigen::Matrix3d MomentumFrame(const Eigen::Vector3d& l_W) {
  const double l = l_W.norm();
  if (!(l > 0)) return Eigen::Matrix3d::Identity();
  const Eigen::Vector3d y = l_W / l;
  Eigen::Vector3d z = Eigen::Vector3d::UnitZ() - y.z() * y;
  // momentum along the vertical: fall back to forward as "up" so the frame stays defined
  if (z.norm() < 1e-12) z = Eigen::Vector3d::UnitX() - y.x() * y;
  z.normalize();
  Eigen::Matrix3d R_WpW;
  R_WpW.row(0) = y.cross(z).transpose();
  R_WpW.row(1) = y.transpose();
  R_WpW.row(2) = z.transpose();
  return R_WpW;
}

BodyAngles SomersaultTiltTwist(const Eigen::Matrix3d& R_WpW, const Eigen::Quaterniond& q_WB) {
  return SomersaultTiltTwist(R_WpW * q_WB.toRotationMatrix());
}

BodyAngles SomersaultTiltTwist(const Eigen::Matrix3d& R) {
  // R = R_y(s) R_x(t) R_z(w) has R(1,2) = -sin t, R(1,0) = cos t sin w, R(1,1) = cos t cos w,
  // R(0,2) = sin s cos t, R(2,2) = cos s cos t.
  BodyAngles a;
  a.tilt = std::asin(std::clamp(-R(1, 2), -1.0, 1.0));
  a.twist = std::atan2(R(1, 0), R(1, 1));
  a.somersault = std::atan2(R(0, 2), R(2, 2));
  return a;
}

double Unwrap(double previous, double raw) {
  constexpr double kTwoPi = 2 * std::numbers::pi;
  // nearest whole turn; nearbyint is one instruction where round is a call (they differ only
  // at exact half turns, where either is right)
  return raw + kTwoPi * std::nearbyint((previous - raw) / kTwoPi);
}

}  // namespace salto
