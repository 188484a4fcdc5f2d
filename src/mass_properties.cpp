#include "salto/mass_properties.hpp"

#include <Eigen/Geometry>  // cross
#include <cassert>

#include "detail/axis_rotation.hpp"
#include "detail/sincos.hpp"

namespace salto {

Workspace::Workspace(const BodyModel& model)
    : R_BS(model.num_segments(), Eigen::Matrix3d::Identity()),
      p_BoSo_B(model.num_segments(), Eigen::Vector3d::Zero()),
      w_BS_B(model.num_segments(), Eigen::Vector3d::Zero()),
      v_BoSo_B(model.num_segments(), Eigen::Vector3d::Zero()),
      p_BoScm_B(model.num_segments(), Eigen::Vector3d::Zero()),
      v_BoScm_B(model.num_segments(), Eigen::Vector3d::Zero()),
      q(Eigen::VectorXd::Zero(model.num_coordinates())),
      qdot(Eigen::VectorXd::Zero(model.num_coordinates())) {}

void UpdateSegmentKinematics(const BodyModel& model, int i, const double* q, const double* qdot,
                             Workspace* ws) {
  const Segment& s = model.segment(i);
  if (s.parent < 0) {
    // the root is frame B itself
    ws->R_BS[i].setIdentity();
    ws->p_BoSo_B[i].setZero();
    ws->w_BS_B[i].setZero();
    ws->v_BoSo_B[i].setZero();
  } else {
    // joint centre rides on the parent
    const int p = s.parent;
    const Eigen::Vector3d r_PoSo_B = ws->R_BS[p] * s.p_PoSo_P;
    ws->p_BoSo_B[i] = ws->p_BoSo_B[p] + r_PoSo_B;
    ws->v_BoSo_B[i] = ws->v_BoSo_B[p] + ws->w_BS_B[p].cross(r_PoSo_B);
    // fixed offset, then each coordinate about its axis in the current joint frame
    Eigen::Matrix3d R = ws->R_BS[p] * s.R_PJ0;
    Eigen::Vector3d w = ws->w_BS_B[p];
    for (size_t k = 0; k < s.axes.size(); ++k) {
      const int c = s.first_coordinate + static_cast<int>(k);
      double sin_q, cos_q;
      detail::SinCos(q[c], &sin_q, &cos_q);
      Eigen::Vector3d u;  // the axis in B
      R = detail::RotatedAbout(R, s.axes[k], cos_q, sin_q, &u);
      w += u * qdot[c];
    }
    ws->R_BS[i] = R;
    ws->w_BS_B[i] = w;
  }
  // the segment's centre of mass
  const Eigen::Vector3d r_SoScm_B = ws->R_BS[i] * s.p_SoScm_S;
  ws->p_BoScm_B[i] = ws->p_BoSo_B[i] + r_SoScm_B;
  ws->v_BoScm_B[i] = ws->v_BoSo_B[i] + ws->w_BS_B[i].cross(r_SoScm_B);
}

void UpdateSegmentPose(const BodyModel& model, int i, const double* q, Workspace* ws) {
  // UpdateSegmentKinematics' formulas without the velocities
  const Segment& s = model.segment(i);
  if (s.parent < 0) {
    ws->R_BS[i].setIdentity();
    ws->p_BoSo_B[i].setZero();
  } else {
    const int p = s.parent;
    ws->p_BoSo_B[i] = ws->p_BoSo_B[p] + ws->R_BS[p] * s.p_PoSo_P;
    Eigen::Matrix3d R = ws->R_BS[p] * s.R_PJ0;
    for (size_t k = 0; k < s.axes.size(); ++k) {
      double sin_q, cos_q;
      detail::SinCos(q[s.first_coordinate + static_cast<int>(k)], &sin_q, &cos_q);
      R = detail::RotatedAbout(R, s.axes[k], cos_q, sin_q);
    }
    ws->R_BS[i] = R;
  }
  ws->p_BoScm_B[i] = ws->p_BoSo_B[i] + ws->R_BS[i] * s.p_SoScm_S;
}

void ComputeSegmentPoses(const BodyModel& model, const double* q, Workspace* ws) {
  for (int i = 0; i < model.num_segments(); ++i) UpdateSegmentPose(model, i, q, ws);
}

void ComputeSegmentKinematics(const BodyModel& model, const double* q, const double* qdot,
                              Workspace* ws) {
  for (int i = 0; i < model.num_segments(); ++i) UpdateSegmentKinematics(model, i, q, qdot, ws);
}

void MassSums::Add(const BodyModel& model, const Workspace& ws, int i) {
  const Segment& s = model.segment(i);
  AddBody(s.mass, ws.R_BS[i] * s.I_Scm_S * ws.R_BS[i].transpose(), ws.p_BoScm_B[i], ws.v_BoScm_B[i],
          ws.w_BS_B[i]);
}

void MassSums::AddBody(double m, const Eigen::Matrix3d& I_Cm_B, const Eigen::Vector3d& p_BoCm_B,
                       const Eigen::Vector3d& v_BoCm_B, const Eigen::Vector3d& w_B) {
  const Eigen::Vector3d r = p_BoCm_B - p_BoP_B;
  mass += m;
  first += m * r;
  linear += m * v_BoCm_B;
  second += I_Cm_B + m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  angular += m * r.cross(v_BoCm_B) + I_Cm_B * w_B;
}

void MassSums::Add(const MassSums& other) {
  mass += other.mass;
  first += other.first;
  linear += other.linear;
  second += other.second;
  angular += other.angular;
}

MassProperties MassSums::Finish() const {
  MassProperties mp;
  mp.mass = mass;
  const Eigen::Vector3d d = first / mass;
  mp.p_BoCm_B = p_BoP_B + d;
  mp.v_BoCm_B = linear / mass;
  mp.I_Cm_B = second - mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  mp.A_B = angular - mass * d.cross(mp.v_BoCm_B);
  return mp;
}

MassProperties SumMassProperties(const BodyModel& model, const Workspace& ws) {
  const auto& segments = model.segments();
  MassProperties mp;
  // whole-body centre of mass and its velocity
  for (size_t i = 0; i < segments.size(); ++i) {
    mp.p_BoCm_B += segments[i].mass * ws.p_BoScm_B[i];
    mp.v_BoCm_B += segments[i].mass * ws.v_BoScm_B[i];
  }
  mp.mass = model.total_mass();
  mp.p_BoCm_B /= mp.mass;
  mp.v_BoCm_B /= mp.mass;
  // Theorem 2: rotated segment inertias, parallel-axis terms and the momentum shift
  for (size_t i = 0; i < segments.size(); ++i) {
    const Segment& s = segments[i];
    const Eigen::Vector3d C = ws.p_BoScm_B[i] - mp.p_BoCm_B;
    const Eigen::Vector3d Cdot = ws.v_BoScm_B[i] - mp.v_BoCm_B;
    const Eigen::Matrix3d I_i = ws.R_BS[i] * s.I_Scm_S * ws.R_BS[i].transpose();
    mp.I_Cm_B += I_i + s.mass * (C.squaredNorm() * Eigen::Matrix3d::Identity() - C * C.transpose());
    mp.A_B += s.mass * C.cross(Cdot) + I_i * ws.w_BS_B[i];
  }
  return mp;
}

Eigen::Matrix3d InertiaAtShape(const BodyModel& model, const Eigen::VectorXd& q) {
  assert(q.size() == model.num_coordinates());
  Workspace ws(model);
  const Eigen::VectorXd qdot = Eigen::VectorXd::Zero(model.num_coordinates());
  return ComputeMassProperties(model, q.data(), qdot.data(), &ws).I_Cm_B;
}

MassProperties ComputeMassProperties(const BodyModel& model, const double* q, const double* qdot,
                                     Workspace* ws) {
  ComputeSegmentKinematics(model, q, qdot, ws);
  return SumMassProperties(model, *ws);
}

}  // namespace salto
