// An independent engine for the full dynamics of a dive: the body as a Simbody multibody model
// (a Free root, prescribed joint angles), integrated by Simbody's own integrator. Used by the
// cross-engine tests to check salto::Simulate. Simbody's headers stay inside the .cpp.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "salto/dive.hpp"

namespace salto::testing {

/// Second time derivative of every prescribed coordinate angle, from the move specs of a motion
/// (salto::Motion gives only angle and rate). Zero outside moves and during linear moves; at a
/// move boundary the one-sided limit `side` is taken, with the same convention as
/// salto::Motion::Evaluate. Sampled (measured) motions are not supported: the constructor throws
/// std::invalid_argument for them.
class ShapeAccelerations {
 public:
  ShapeAccelerations(const BodyModel& body, const Motion& motion);

  /// d^2 q_i / dt^2 (rad/s^2) of coordinate i at time t (s).
  double operator()(int i, double t, Motion::Side side = Motion::Side::kRight) const;

 private:
  struct Track {
    double start = 0;
    std::vector<Move> moves;
  };
  std::vector<Track> tracks_;  // per model coordinate
};

/// The outcome of one Simbody run.
struct SimbodyRun {
  double time = 0;                                           ///< final time, s
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  ///< root orientation in ground, w >= 0
  Eigen::Vector3d L_B = Eigen::Vector3d::Zero();   ///< final momentum about the CoM, root frame
  Eigen::Vector3d l_W0 = Eigen::Vector3d::Zero();  ///< momentum about the CoM in ground at t = 0
  /// |l_W(0) - dive.L0_B| / |L0_B|: how well the initial velocity solve hit the take-off momentum.
  double initial_momentum_error = 0;
  /// max over accepted steps of |l_W(t) - l_W(0)| / |l_W(0)|, Simbody's own momentum in ground.
  double momentum_drift = 0;
  double max_com_speed = 0;  ///< max over accepted steps of |v_CoM| in ground, m/s
  int mobilized_bodies = 0;  ///< including the massless ones between pins, excluding Ground
  long steps = 0;            ///< accepted steps over all intervals
  long realizations = 0;     ///< Simbody realizations over all intervals
  double wall_seconds = 0;   ///< model building and integration
  double integration_seconds = 0;  ///< integration alone (initial velocity solve included)
};

/// Simbody's error-controlled one-step integrators (SimTK::Integrator subclasses). Its
/// CPodesIntegrator (BDF or Adams) is left out: on these models its step size collapses to
/// ~1e-18 s inside the first move and it never finishes.
enum class SimbodyIntegrator {
  kRungeKuttaMerson,    ///< RungeKuttaMersonIntegrator, 4(5): the default
  kRungeKuttaFeldberg,  ///< RungeKuttaFeldbergIntegrator, 4(5)
  kRungeKutta3,         ///< RungeKutta3Integrator, 2(3)
};

/// Options of SimulateWithSimbody.
struct SimbodyOptions {
  double accuracy = 1e-12;  ///< Simbody's relative accuracy per step (and constraint tolerance)
  SimbodyIntegrator integrator = SimbodyIntegrator::kRungeKuttaMerson;
  /// Realise the momentum after every accepted step for momentum_drift and max_com_speed; off
  /// for timing, as it costs a velocity realisation per step.
  bool observe = true;
};

/// Builds `dive` as a Simbody model and integrates it from t = 0 to dive.duration with a
/// Runge-Kutta-Merson integrator at relative accuracy `accuracy`, one integrator run per
/// interval between consecutive breakpoints of the motion. No gravity; the root is a Free
/// mobilizer from Ground (= the space frame W); every coordinate is a Pin whose angle is
/// prescribed by dive.motion. The initial root velocity is chosen from Simbody's own momentum
/// map so that the momentum about the system CoM is dive.L0_B and the CoM is at rest.
SimbodyRun SimulateWithSimbody(const Dive& dive, double accuracy);

/// The same with a choice of integrator and without the per-step observation if asked
/// (bench/simbody_bench.cpp).
SimbodyRun SimulateWithSimbody(const Dive& dive, const SimbodyOptions& options);

}  // namespace salto::testing
