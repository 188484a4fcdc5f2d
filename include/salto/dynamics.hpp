// The reduced Euler equations of a shape-changing body (the paper's Theorem 1) and the
// reconstruction of the orientation, as a pure right-hand side for an ODE integrator.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "salto/body.hpp"
#include "salto/mass_properties.hpp"
#include "salto/motion.hpp"

namespace salto {

/// Body angular velocity from Theorem 1: Omega_B = I^-1 (L_B - A_B), rad/s.
Eigen::Vector3d AngularVelocity(const MassProperties& mp, const Eigen::Vector3d& L_B);

/// ODE state: [L_B / l_ref (3), q_WB = (w, x, y, z) (4), phase (1)], where l_ref scales L_B to
/// order one (|L_B(0)|, or 1 kg m^2/s for a dive without momentum) and phase = int L_B.Omega dt
/// / l_ref, which is the dynamic phase (1/l) int L.Omega dt of the paper's Cabrera theorem.
using DiveState = std::array<double, 8>;

/// Right-hand side of the ODE on one interval [t0, t1] between breakpoints:
///   L_B' = L_B x Omega, q_WB' = q_WB (0, Omega) / 2, phase' = L_B.Omega / l_ref.
/// Owns its scratch workspace, so use one per thread. Per interval it sums the segments that
/// do not move relative to B once (MassSums) and per evaluation only the moving ones, a driven
/// segment (one whose own joint moves) together with the segments welded below it as one rigid
/// body; where no coordinate moves, I^-1 is computed once (A = 0 there). A body swung by a
/// single moving coordinate from a parent fixed in B (an arm at the shoulder, a leg at the hip)
/// costs a few multiply-adds: its terms are trigonometric polynomials in that angle, fitted
/// exactly per interval.
///
/// During a move I^-1 and I^-1 A depend on time alone, and a Runge-Kutta step asks for them at
/// repeated times (rkf78's 13 stages fall on 10 distinct times, the first of a step on the last
/// of the one before, a rejected step retries from the same time), so recent times are
/// remembered (a small table indexed by a hash of the time): the same time gives the same bits
/// without summing the segments again. Since they depend on time alone, an integrator can also
/// have them computed ahead for all of a step's stage times at once (PrepareStages), which lets
/// the evaluations overlap instead of each waiting on its own chain of dependent operations, and
/// read them by stage (StageDerivative), with no lookup at all (salto's rkf78).
class ReducedDynamics {
 public:
  ReducedDynamics(const BodyModel& model, const Motion& motion, double l_ref);

  /// Restricts evaluation to [t0, t1]: at t1 the motion's left limit is used.
  void SetInterval(double t0, double t1);
  bool interval_is_rigid() const { return rigid_; }
  /// I about the CoM in B during a rigid interval, kg m^2.
  const Eigen::Matrix3d& rigid_inertia() const { return I_rigid_; }

  void operator()(const DiveState& x, DiveState& dxdt, double t);

  /// Computes the shape terms at the stage times t + c[k] h, k < c.size() <= kMaxStages, of one
  /// Runge-Kutta step (t, h in s) together and keeps them for StageDerivative, without the
  /// lookups of the remembered times: stages with equal nodes share one computation, and the
  /// step's start reuses the terms of the step prepared before when it ended or started there
  /// (the next step, or a retry). The values are those operator() computes, bit for bit.
  void PrepareStages(double t, double h, std::span<const double> c);
  static constexpr int kMaxStages = 16;
  /// operator() at stage k of the step last prepared by PrepareStages.
  void StageDerivative(int k, const DiveState& x, DiveState& dxdt);

  /// Omega_B at time t for state x (no evaluation counted).
  Eigen::Vector3d Omega(const DiveState& x, double t);

  double l_ref() const { return l_ref_; }
  long evaluations() const { return evaluations_; }
  /// Bodies of the current interval summed as composites with their own kinematics, and as
  /// swung trigonometric polynomials (diagnostics of the fast paths).
  int num_composites() const { return static_cast<int>(composites_.size()); }
  int num_swung_bodies() const { return static_cast<int>(swung_.size()); }
  /// True when the current interval's shape terms come from one common angle (below).
  bool common_angle() const { return common_.has_value(); }
  /// True when the current interval's moving bodies are all swung limbs with moves of their own
  /// (no composites, no measured angles) but no common angle: their terms are summed for many
  /// times at once.
  bool limbs_only() const { return !swung_moves_.empty() && !common_; }
  /// How often the segment sums of Theorem 2 were made (once per distinct time of a move).
  long shape_evaluations() const { return shape_evaluations_; }

 private:
  // Half of l_ref I^-1 (J_B, rad/s per unit of the scaled state) and of I^-1 A (b_B, rad/s) at
  // one time: Omega_B / 2 = J_B x[0..2] - b_B. Halves, because q' = q (0, Omega / 2) needs the
  // half and L' = 2 L x (Omega / 2) is as exact: scaling by 2 rounds nothing, and one multiply
  // less lies on the chain from stage to stage.
  struct ShapeTerms {
    Eigen::Matrix3d J_B;
    Eigen::Vector3d b_B;
  };
  // Omega_B / 2 from ShapeTerms (rigid: J_rigid_, b = 0) and l = x[0..2], summed so that the
  // terms in l arrive last: the shortest chain of dependent operations from l
  static Eigen::Vector3d HalfOmega(const Eigen::Matrix3d& J, const Eigen::Vector3d& b,
                                   const Eigen::Vector3d& l) {
    return {(J(0, 0) * l.x() - b.x()) + (J(0, 1) * l.y() + J(0, 2) * l.z()),
            (J(1, 1) * l.y() - b.y()) + (J(1, 0) * l.x() + J(1, 2) * l.z()),
            (J(2, 2) * l.z() - b.z()) + (J(2, 0) * l.x() + J(2, 1) * l.y())};
  }
  // Remembered times: an open-addressing table (linear probing from a hash of the time's bits),
  // cleared when half full, so that a lookup is one or two compares.
  static constexpr int kShapeCacheBits = 7;
  static constexpr int kShapeCache = 1 << kShapeCacheBits;
  // the entry remembered for time t, or nullptr
  const ShapeTerms* Remembered(double t) const;
  // an entry for time t, not remembered yet, marked as t's (clearing the table when half full)
  ShapeTerms* Claim(double t);
  void ForgetShapes();
  const ShapeTerms& ShapeAt(double t);
  // ShapeAt for a time not remembered: computed and remembered (ShapeAt's hit stays inline)
  const ShapeTerms& NewShapeAt(double t);
  // The terms of the common angle at the n <= kShapeBatch times t[i] into *out[i], one formula
  // step at a time over all times (ShapeAt's and PrepareStages' one code, so the same bits).
  static constexpr int kShapeBatch = 16;
  void CommonShapes(const double* t, int n, ShapeTerms* const* out) const;
  // The same when every moving coordinate swings one body with a move of its own (swung_moves_
  // not empty): the limbs' terms over all times, then Theorem 2's sums per time.
  void SwungShapes(const double* t, int n, ShapeTerms* const* out) const;
  // From I_Cm_B's xx, yy, zz, xy, xz, yz (kg m^2) and A_B (kg m^2/s) at n times, l_ref I^-1 and
  // I^-1 A into *out[i]
  void StoreShapes(const double (*I)[kShapeBatch], const double (*A)[kShapeBatch], int n,
                   ShapeTerms* const* out) const;
  // CommonShapes or SwungShapes, whichever this interval takes
  void BatchShapes(const double* t, int n, ShapeTerms* const* out) const {
    if (common_)
      CommonShapes(t, n, out);
    else
      SwungShapes(t, n, out);
  }

  const BodyModel& model_;
  const Motion& motion_;
  double l_ref_;
  double t1_ = 0;
  bool rigid_ = false;
  Eigen::Matrix3d I_rigid_, J_rigid_;  // I (kg m^2) and l_ref I^-1 / 2 of a rigid interval
  // Omega_B / 2 (rad/s) at state x and time t: Omega's and the right-hand side's one formula
  Eigen::Vector3d HalfOmegaOf(const DiveState& x, double t);
  // the right-hand side given Omega_B / 2: operator()'s and StageDerivative's one formula
  static void Derivative(const DiveState& x, const Eigen::Vector3d& W_half, DiveState& dxdt);
  // PrepareStages' terms: two banks, this step's and the one before (whose start or end may be
  // this step's start), each with the stage times and a pointer per stage into its terms
  struct StageBank {
    std::array<double, kMaxStages> t;
    std::array<ShapeTerms, kMaxStages> terms;
    std::array<const ShapeTerms*, kMaxStages> of;
    int n = 0;
  };
  std::array<StageBank, 2> banks_;
  int bank_ = 0;
  const double* nodes_ = nullptr;              // the c last prepared for, and for each stage
  std::array<int, kMaxStages> first_equal_{};  // the first stage with the same node
  Workspace ws_;
  MassSums static_sums_;  // segments fixed relative to B during the interval
  // a driven segment with the segments welded below it for the interval, in its frame S
  struct Composite {
    int segment = 0;
    double mass = 0;                                     // kg
    Eigen::Vector3d p_SoCm_S = Eigen::Vector3d::Zero();  // m
    Eigen::Matrix3d I_Cm_S = Eigen::Matrix3d::Zero();    // kg m^2, about its CoM
  };
  // A composite swung by one coordinate q from a parent fixed in B: its terms of the sums about
  // the fixed point are trigonometric polynomials of degree 2 in q (a rotation enters its
  // inertia twice), times qdot for the momenta. Coefficients of 1, cos q, sin q, cos 2q, sin 2q.
  struct SwungBody {
    int coordinate = 0;
    double mass = 0;
    // rows: first (3), second xx, yy, zz, xy, xz, yz (6), then per unit rate linear (3) and
    // angular (3); one matrix, so that Eigen vectorises the sum
    Eigen::Matrix<double, 15, 5> terms;
  };
  using SwungTerms = Eigen::Matrix<double, 15, 1>;  // rows as SwungBody's, momenta at the rates
  // Every moving coordinate of the interval swings one body, with moves of the same timing and
  // profile whose spans agree up to sign: q_i(t) = q_i(start of move) + sigma_i u(t). Then the
  // whole body's I about its CoM and A / u' are trigonometric polynomials of degree 2 in u (its
  // CoM terms are products of two of degree 1), fitted once per interval, and an evaluation is
  // one sine and cosine, a 9x5 matrix-vector product and a 3x3 inverse (the one-armed diver;
  // both arms swung as mirror images).
  struct CommonAngle {
    MovePiece u;  // the move of u, from 0 to its span
    // columns: coefficients of 1, cos u, sin u, cos 2u, sin 2u; rows: I_Cm_B (kg m^2) xx, yy, zz,
    // xy, xz, yz, then A_B / u' (kg m^2) x, y, z. One matrix, so that Eigen vectorises the sum.
    Eigen::Matrix<double, 9, 5> terms;
  };
  void AddComposite(const Composite& c, MassSums* sums) const;
  SwungBody Swing(const Composite& c, int coordinate);
  // Adds a swung body's terms at angle q (cos q, sin q given) and rate qdot to *terms.
  static void AddSwung(const SwungBody& b, double c, double s, double qdot, SwungTerms* terms);
  // Adds the swung bodies' summed terms (and their mass) to *sums.
  void AddSwungTerms(const SwungTerms& terms, MassSums* sums) const;
  // The fit of CommonAngle when this interval allows it (after swung_ and moves_ are made).
  std::optional<CommonAngle> FitCommonAngle();

  // SetInterval's per-segment flags and FitCommonAngle's per-limb starts, kept so that setting
  // an interval allocates nothing once the first has sized them
  struct IntervalScratch {
    std::vector<char> driven, moves, posed, carries_posed;
    std::vector<int> carrier;
    std::vector<std::array<double, 3>> from_sign;  // cos, sin of q at a move's start; its sign
  };
  IntervalScratch scratch_;
  std::vector<int> posed_;  // moving segments whose pose each evaluation needs, parents-first
  std::vector<Composite> composites_;
  std::vector<SwungBody> swung_;
  double swung_mass_ = 0;                // kg
  std::vector<int> moving_coordinates_;  // measured coordinates that change in the interval
  std::vector<std::pair<int, MovePiece>> moves_;  // the others, each with the move spanning it
  // each swung body's move, when every moving coordinate swings one body with a move; else empty
  std::vector<const MovePiece*> swung_moves_;
  std::optional<CommonAngle> common_;
  // times (s) and terms remembered, apart so that a probe reads only times; NaN marks a free
  // entry (it equals no time)
  std::array<double, kShapeCache> cache_t_;
  std::array<ShapeTerms, kShapeCache> cache_;
  int cache_used_ = 0;
  long evaluations_ = 0;
  long shape_evaluations_ = 0;
};

}  // namespace salto
