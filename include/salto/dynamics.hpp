// The reduced Euler equations of a shape-changing body (the paper's Theorem 1) and the
// reconstruction of the orientation, as a pure right-hand side for an ODE integrator.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>

#include "salto/body.hpp"
#include "salto/mass_properties.hpp"
#include "salto/motion.hpp"

namespace salto {

namespace detail {
class DynamicsEngine;
}  // namespace detail

/// Body angular velocity from Theorem 1: Omega_B = I^-1 (L_B - A_B), rad/s.
Eigen::Vector3d AngularVelocity(const MassProperties& mp, const Eigen::Vector3d& L_B);

/// ODE state: [L_B / l_ref (3), q_WB = (w, x, y, z) (4), phase (1)], where l_ref scales L_B to
/// order one (|L_B(0)|, or 1 kg m^2/s for a dive without momentum) and phase = int L_B.Omega dt
/// / l_ref, which is the dynamic phase (1/l) int L.Omega dt of the paper's Cabrera theorem.
using DiveState = std::array<double, 8>;

/// Right-hand side of the ODE on one interval [t0, t1] between breakpoints of the motion:
///   L_B' = L_B x Omega, q_WB' = q_WB (0, Omega) / 2, phase' = L_B.Omega / l_ref,
/// with Omega = I^-1 (L_B - A) from Theorems 1 and 2 at the shape of time t. For an integrator
/// of one's own (Simulate integrates these equations itself). Owns its scratch workspace, so
/// use one per thread; model and motion must outlive it.
///
/// Per interval the segments that do not move relative to B are summed once and per
/// evaluation only the moving ones, each driven segment with the segments welded below it as one
/// body; a rigid interval computes I^-1 once; limbs swung alike on one common angle cost a few
/// multiply-adds (one fitted trigonometric polynomial); the terms of recent times are
/// remembered, so the stages of a Runge-Kutta step that share a time share the work.
class ReducedDynamics {
 public:
  /// l_ref: the scale of L_B in the state, kg m^2/s (> 0).
  ReducedDynamics(const BodyModel& model, const Motion& motion, double l_ref);
  ~ReducedDynamics();
  /// Movable, not copyable; a moved-from object may only be assigned to or destroyed.
  ReducedDynamics(ReducedDynamics&&) noexcept;
  /// Move assignment; a moved-from object may only be assigned to or destroyed.
  ReducedDynamics& operator=(ReducedDynamics&&) noexcept;

  /// Restricts evaluation to [t0, t1] (s), between consecutive breakpoints or knots of the
  /// motion (Motion::Breakpoints, Motion::Knots): at t1 the motion's left limit is used.
  void SetInterval(double t0, double t1);
  /// True when no coordinate moves in the interval.
  bool interval_is_rigid() const;
  /// I about the CoM in B during a rigid interval, kg m^2.
  const Eigen::Matrix3d& rigid_inertia() const;

  /// dxdt = f(x, t) for t (s) in the interval.
  void operator()(const DiveState& x, DiveState& dxdt, double t);
  /// Omega_B (rad/s) at time t (s) for state x (no evaluation counted).
  Eigen::Vector3d Omega(const DiveState& x, double t);

  double l_ref() const;      ///< kg m^2/s
  long evaluations() const;  ///< calls of operator() so far

 private:
  std::unique_ptr<detail::DynamicsEngine> engine_;
};

}  // namespace salto
