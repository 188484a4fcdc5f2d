// The reduced dynamics as the simulation driver and the tests use them: salto::ReducedDynamics
// (salto/dynamics.hpp) with the integrator's stage interface and the diagnostics of its
// evaluation paths.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "detail/common_angle.hpp"
#include "detail/inertia_terms.hpp"
#include "detail/posed_bodies.hpp"
#include "detail/swung_bodies.hpp"
#include "detail/time_cache.hpp"
#include "salto/body.hpp"
#include "salto/dynamics.hpp"
#include "salto/mass_properties.hpp"
#include "salto/motion.hpp"

namespace salto::detail {

/// The right-hand side of the ODE on one interval [t0, t1] between breakpoints (the paper's
/// Theorem 1 with the orientation and the dynamic phase; salto::ReducedDynamics documents the
/// equations). Owns its scratch workspace, so use one per thread.
///
/// Per interval it sums the segments that do not move relative to B once (MassSums) and per
/// evaluation only the moving ones, a driven segment (one whose own joint moves) together with
/// the segments welded below it as one rigid body (Composite); where no coordinate moves, I^-1
/// is computed once (A = 0 there). The evaluation paths of a move:
///   - common angle (CommonAngle): every moving limb on one angle, one fitted polynomial;
///   - general (PosedBodies): the composites posed segment by segment, any moves, joints of
///     several axes, chains, measured angles.
/// Both evaluate many times at once, as structures of arrays that the compiler vectorises.
///
/// During a move the inertia terms (InertiaTerms) depend on time alone, so the engine
/// remembers recent times (TimeCache): the same time gives the same bits without summing the
/// segments again. An integrator can also have them computed ahead for all of a step's stage
/// times at once (PrepareStages), one batch of independent times, and read them by stage
/// (StageDerivative), with no lookup at all (salto's rkf78).
class DynamicsEngine {
 public:
  DynamicsEngine(const BodyModel& model, const Motion& motion, double l_ref);

  /// Restricts evaluation to [t0, t1] (s): at t1 the motion's left limit is used.
  void SetInterval(double t0, double t1);
  bool interval_is_rigid() const { return rigid_; }
  /// I about the CoM in B during a rigid interval, kg m^2.
  const Eigen::Matrix3d& rigid_inertia() const { return I_rigid_; }

  /// dxdt = f(x, t) (salto::ReducedDynamics::operator()).
  void operator()(const DiveState& x, DiveState& dxdt, double t);
  /// Omega_B (rad/s) at time t for state x (no evaluation counted).
  Eigen::Vector3d Omega(const DiveState& x, double t);

  /// Computes the inertia terms at the stage times t + c[k] h, k < c.size() <= kMaxStages, of one
  /// Runge-Kutta step (t, h in s) together and keeps them for StageDerivative, without the
  /// lookups of the remembered times: stages with equal nodes share one computation, and the
  /// step's start reuses the terms of the step prepared before when it ended or started there
  /// (the next step, or a retry). The values are those operator() computes, bit for bit.
  void PrepareStages(double t, double h, std::span<const double> c);
  static constexpr int kMaxStages = 16;
  /// operator() at stage k of the step last prepared by PrepareStages.
  void StageDerivative(int k, const DiveState& x, DiveState& dxdt);

  double l_ref() const { return l_ref_; }
  long evaluations() const { return evaluations_; }
  /// Bodies of the current interval posed as composites, and fitted as limbs on the common
  /// angle.
  int num_composites() const { return static_cast<int>(composites_.size()); }
  int num_swung_bodies() const { return static_cast<int>(swung_.bodies.size()); }
  /// True when the current interval takes the common-angle path.
  bool common_angle() const { return common_.has_value(); }
  /// How often the segment sums of Theorem 2 were made (once per distinct time of a move).
  long inertia_evaluations() const { return inertia_evaluations_; }

 private:
  // Omega_B / 2 (rad/s) at state x and time t: Omega's and the right-hand side's one formula
  Eigen::Vector3d HalfOmegaOf(const DiveState& x, double t);
  // the right-hand side given Omega_B / 2: operator()'s and StageDerivative's one formula
  static void Derivative(const DiveState& x, const Eigen::Vector3d& W_half, DiveState& dxdt);
  // the shape at time t into ws_.q and the poses and sums about p_BoP_B_ of the segments whose
  // pose changed since the last call
  void PoseAt(double t);
  const InertiaTerms& InertiaAt(double t);
  // InertiaAt for a time not remembered: computed and remembered (InertiaAt's hit stays inline)
  const InertiaTerms& NewInertiaAt(double t);
  // the inertia terms at n times by the path this interval takes
  void BatchInertia(const double* t, int n, InertiaTerms* const* out) {
    if (common_)
      common_->Evaluate(t, n, l_ref_, out);
    else
      posed_bodies_.Evaluate(static_sums_, l_ref_, t, n, out);
  }

  const BodyModel& model_;
  const Motion& motion_;
  double l_ref_;
  double t1_ = 0;
  bool rigid_ = false;
  Eigen::Matrix3d I_rigid_, J_rigid_;  // I (kg m^2) and l_ref I^-1 / 2 of a rigid interval
  // PrepareStages' terms: two banks, this step's and the one before (whose start or end may be
  // this step's start), each with the stage times and a pointer per stage into its terms
  struct StageBank {
    std::array<double, kMaxStages> t;
    std::array<InertiaTerms, kMaxStages> terms;
    std::array<const InertiaTerms*, kMaxStages> of;
    int n = 0;
  };
  std::array<StageBank, 2> banks_;
  int bank_ = 0;
  const double* nodes_ = nullptr;              // the c last prepared for, and for each stage
  std::array<int, kMaxStages> first_equal_{};  // the first stage with the same node
  Workspace ws_;
  Eigen::Vector3d p_BoP_B_;             // the reference point of all sums, m, fixed in B
  std::vector<MassSums> segment_sums_;  // each segment's sums at its pose in ws_, at rest
  std::vector<double> q_posed_;         // the shape of the poses in ws_
  bool posed_known_ = false;
  MassSums static_sums_;  // segments fixed relative to B during the interval

  // SetInterval's per-segment flags and the common angle's per-limb starts, kept so that
  // setting an interval allocates nothing once the first has sized them
  struct IntervalScratch {
    std::vector<char> moving, changed, driven, moves, posed, carries_posed;
    std::vector<int> carrier, swinging;
    std::vector<int> measured_before;  // the interval before's, for spans between knots
    std::vector<std::pair<int, MovePiece>> moves_before;
    std::vector<std::array<double, 3>> from_sign;
  };
  IntervalScratch scratch_;
  std::vector<int> posed_;  // moving segments whose pose each evaluation needs, parents-first
  std::vector<Composite> composites_;
  SwungBodies swung_;
  std::vector<int> moving_coordinates_;  // measured coordinates that change in the interval
  std::vector<CubicPiece> pieces_;       // and the cubic each follows there
  std::vector<std::pair<int, MovePiece>> moves_;  // the others, each with the move spanning it
  // each swung body's move, when the common angle applies; else empty
  std::vector<const MovePiece*> swung_moves_;
  std::optional<CommonAngle> common_;
  PosedBodies posed_bodies_;  // the general path, planned when the common angle does not apply
  bool planned_ = false;      // the interval before took the general path
  static constexpr int kInertiaCacheBits = 7;
  TimeCache<InertiaTerms, kInertiaCacheBits> cache_;
  long evaluations_ = 0;
  long inertia_evaluations_ = 0;
};

}  // namespace salto::detail
