#include "salto/body_summary.hpp"

#include <Eigen/Eigenvalues>
#include <cassert>

#include "salto/mass_properties.hpp"

namespace salto {

PrincipalAxes ComputePrincipalAxes(const Eigen::Matrix3d& I) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  PrincipalAxes p;
  p.moments = eig.eigenvalues();
  p.axes = eig.eigenvectors();
  for (int k = 0; k < 2; ++k) {
    Eigen::Index largest;
    p.axes.col(k).cwiseAbs().maxCoeff(&largest);
    if (p.axes(largest, k) < 0) p.axes.col(k) *= -1;
  }
  p.axes.col(2) = p.axes.col(0).cross(p.axes.col(1));
  return p;
}

BodySummary SummariseBody(const BodyModel& model, const Eigen::VectorXd& q) {
  assert(q.size() == model.num_coordinates());
  Workspace ws(model);
  ws.qdot.setZero();
  const MassProperties mp = ComputeMassProperties(model, q.data(), ws.qdot.data(), &ws);
  BodySummary s;
  s.mass = mp.mass;
  s.p_BoCm_B = mp.p_BoCm_B;
  s.I_Cm_B = mp.I_Cm_B;
  s.principal = ComputePrincipalAxes(mp.I_Cm_B);
  for (int i = 0; i < model.num_segments(); ++i) {
    const Segment& seg = model.segment(i);
    SegmentSummary g;
    g.name = seg.name;
    if (seg.parent >= 0) g.parent = model.segment(seg.parent).name;
    g.mass = seg.mass;
    g.p_BoScm_B = ws.p_BoScm_B[i];
    g.principal = ComputePrincipalAxes(ws.R_BS[i] * seg.I_Scm_S * ws.R_BS[i].transpose());
    s.segments.push_back(std::move(g));
  }
  return s;
}

}  // namespace salto
