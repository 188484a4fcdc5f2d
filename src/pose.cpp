#include "salto/pose.hpp"

#include <Eigen/Eigenvalues>

namespace salto {

InertiaEllipsoid EquivalentEllipsoid(const Segment& segment) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(segment.I_Scm_S);
  const Eigen::Vector3d J = eig.eigenvalues();
  // J_x = m (b^2 + c^2) / 5 and cyclic, solved for the squared semi-axes
  const double k = 5.0 / (2.0 * segment.mass);
  const Eigen::Vector3d a2(k * (J[1] + J[2] - J[0]), k * (J[0] + J[2] - J[1]),
                           k * (J[0] + J[1] - J[2]));
  InertiaEllipsoid e{eig.eigenvectors(), a2.cwiseMax(0.0).cwiseSqrt()};
  if (e.R_SE.determinant() < 0) e.R_SE.col(2) *= -1;  // a rotation, not a reflection
  return e;
}

BodyPoser::BodyPoser(const BodyModel& model)
    : model_(model), ws_(model), poses_(model.num_segments()) {
  for (const Segment& s : model.segments()) ellipsoids_.push_back(EquivalentEllipsoid(s));
}

const std::vector<SegmentPose>& BodyPoser::Pose(const Motion& motion, double t,
                                                const Eigen::Quaterniond& q_WB) {
  motion.Evaluate(t, ws_.q.data(), ws_.qdot.data());
  const MassProperties mp = ComputeMassProperties(model_, ws_.q.data(), ws_.qdot.data(), &ws_);
  const Eigen::Matrix3d R_WB = q_WB.normalized().toRotationMatrix();
  for (int i = 0; i < model_.num_segments(); ++i) {
    SegmentPose& p = poses_[i];
    p.p_CmSo_W = R_WB * (ws_.p_BoSo_B[i] - mp.p_BoCm_B);
    p.p_CmScm_W = R_WB * (ws_.p_BoScm_B[i] - mp.p_BoCm_B);
    p.R_WE = R_WB * ws_.R_BS[i] * ellipsoids_[i].R_SE;
  }
  return poses_;
}

}  // namespace salto
