// A frame turned about one of its own axes: Rodrigues' formula applied to the frame.
#pragma once

#include <Eigen/Core>

namespace salto::detail {

/// R Rot(a, q) for a unit axis a given in the turned frame, from cos q and sin q:
///   R Rot(a, q) = u a^T + cos q (R - u a^T) + sin q R [a]x,  u = R a,
/// Rodrigues' formula Rot(a, q) = a a^T + cos q (1 - a a^T) + sin q [a]x multiplied out, which
/// also gives u, the axis in the frame of R (the joint's angular velocity is u q'). The posed
/// bodies' batched kinematics use the same formula entry by entry.
inline Eigen::Matrix3d RotatedAbout(const Eigen::Matrix3d& R, const Eigen::Vector3d& a, double c,
                                    double s, Eigen::Vector3d* u_out = nullptr) {
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r) {
    const double m0 = R(r, 0), m1 = R(r, 1), m2 = R(r, 2);
    const double u = m0 * a.x() + m1 * a.y() + m2 * a.z();
    if (u_out) (*u_out)[r] = u;
    // row r of R [a]x
    const double x0 = m1 * a.z() - m2 * a.y(), x1 = m2 * a.x() - m0 * a.z(),
                 x2 = m0 * a.y() - m1 * a.x();
    const double ua0 = u * a.x(), ua1 = u * a.y(), ua2 = u * a.z();
    out(r, 0) = ua0 + (c * (m0 - ua0) + s * x0);
    out(r, 1) = ua1 + (c * (m1 - ua1) + s * x1);
    out(r, 2) = ua2 + (c * (m2 - ua2) + s * x2);
  }
  return out;
}

}  // namespace salto::detail
