// Whole-body mass properties of a shape: centre of mass, inertia I and momentum shift A in the
// root frame B (the paper's Theorem 2), for a tree of any depth.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "salto/body.hpp"

namespace salto {

/// Per-evaluation scratch sized from one model: poses and velocities of every segment relative
/// to the root frame B. One workspace per thread; the model itself is never written.
struct Workspace {
  /// Scratch sized for `model`: identity poses, zero velocities, q = qdot = 0.
  explicit Workspace(const BodyModel& model);

  std::vector<Eigen::Matrix3d> R_BS;       ///< orientation of each segment in B
  std::vector<Eigen::Vector3d> p_BoSo_B;   ///< position of each segment's origin (joint), m
  std::vector<Eigen::Vector3d> w_BS_B;     ///< angular velocity of S relative to B, in B, rad/s
  std::vector<Eigen::Vector3d> v_BoSo_B;   ///< velocity of S's origin relative to B, in B, m/s
  std::vector<Eigen::Vector3d> p_BoScm_B;  ///< each segment's centre of mass, m
  std::vector<Eigen::Vector3d> v_BoScm_B;  ///< its velocity relative to B, m/s
  /// \var q
  /// Shape buffer for callers, rad, num_coordinates() entries.
  Eigen::VectorXd q, qdot;  ///< shape-rate buffer for callers, rad/s, as q
};

/// Mass properties of the whole body at one shape and shape velocity, all in the root frame B.
struct MassProperties {
  double mass = 0;                                     ///< kg
  Eigen::Vector3d p_BoCm_B = Eigen::Vector3d::Zero();  ///< whole-body centre of mass C, m
  Eigen::Vector3d v_BoCm_B = Eigen::Vector3d::Zero();  ///< its velocity relative to B, m/s
  Eigen::Matrix3d I_Cm_B = Eigen::Matrix3d::Zero();    ///< inertia I about C, kg m^2
  Eigen::Vector3d A_B = Eigen::Vector3d::Zero();       ///< momentum shift A, kg m^2/s
};

/// Poses and velocities of every segment relative to B for shape q (rad) and shape velocity
/// qdot (rad/s), one pass outward from the root: a grandchild's velocity includes its parents'.
void ComputeSegmentKinematics(const BodyModel& model, const double* q, const double* qdot,
                              Workspace* ws);

/// The poses alone (R_BS, p_BoSo_B, p_BoScm_B) of every segment for shape q (rad), one pass
/// outward from the root; the velocities in `ws` are left as they are. For a body held at a
/// shape, where the velocities are zero.
void ComputeSegmentPoses(const BodyModel& model, const double* q, Workspace* ws);
/// The pose alone of segment i, from its parent's pose already in `ws` (parents-first).
void UpdateSegmentPose(const BodyModel& model, int i, const double* q, Workspace* ws);
/// The same for segment i alone, from its parent's entries already in `ws` (parents-first).
void UpdateSegmentKinematics(const BodyModel& model, int i, const double* q, const double* qdot,
                             Workspace* ws);

/// Additive mass moments of a set of segments about a fixed point P of B (p_BoP_B): the sums
/// from which Theorem 2's I and A follow by one parallel-axis shift. Summing about a point near
/// the centre of mass keeps the shift free of cancellation. Sets of segments add, so the part
/// of a body that does not move during an interval can be summed once.
struct MassSums {
  Eigen::Vector3d p_BoP_B = Eigen::Vector3d::Zero();  ///< the reference point, m
  double mass = 0;                                    ///< kg
  Eigen::Vector3d first = Eigen::Vector3d::Zero();    ///< sum m_i r_i, r_i = p_i - P, kg m
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();   ///< sum m_i v_i, kg m/s
  Eigen::Matrix3d second =
      Eigen::Matrix3d::Zero();  ///< sum R_i I_i R_i^T + m_i (|r_i|^2 1 - r_i r_i^T), kg m^2
  Eigen::Vector3d angular =
      Eigen::Vector3d::Zero();  ///< sum m_i r_i x v_i + R_i I_i R_i^T w_i, kg m^2/s

  /// Adds segment i with its kinematics in `ws`.
  void Add(const BodyModel& model, const Workspace& ws, int i);
  /// Adds one rigid body of mass m (kg) with inertia I_Cm_B about its centre of mass (kg m^2, in
  /// B), centre of mass p_BoCm_B (m) moving at v_BoCm_B (m/s) and angular velocity w_B (rad/s)
  /// relative to B.
  void AddBody(double m, const Eigen::Matrix3d& I_Cm_B, const Eigen::Vector3d& p_BoCm_B,
               const Eigen::Vector3d& v_BoCm_B, const Eigen::Vector3d& w_B);
  /// Adds another set summed about the same point.
  void Add(const MassSums& other);
  /// Theorem 2 from the sums: CoM c = P + first / mass, I = second - mass (|d|^2 1 - d d^T) with
  /// d = c - P, A = angular - mass d x c', c' = linear / mass.
  MassProperties Finish() const;
};

/// The paper's Theorem 2, in B, from the kinematics already in `ws`:
///   I = sum_i R_i I_i R_i^T + m_i (|C_i|^2 1 - C_i C_i^T),
///   A = sum_i m_i C_i x C_i' + R_i I_i R_i^T w_i,
/// with C_i the segment's CoM relative to the whole-body CoM, C_i' its velocity relative to B
/// and w_i its angular velocity relative to B, expressed in B (R_i I_i Omega_{alpha_i} in the
/// paper, whose Omega_{alpha_i} is the same vector in the segment frame).
MassProperties SumMassProperties(const BodyModel& model, const Workspace& ws);

/// Both steps: kinematics then mass properties for shape q and shape velocity qdot.
MassProperties ComputeMassProperties(const BodyModel& model, const double* q, const double* qdot,
                                     Workspace* ws);

/// The inertia I about the whole-body CoM in B (kg m^2) of the body held at shape q (rad,
/// num_coordinates() entries, qdot = 0): Theorem 2's I with a workspace of its own.
Eigen::Matrix3d InertiaAtShape(const BodyModel& model, const Eigen::VectorXd& q);

}  // namespace salto
