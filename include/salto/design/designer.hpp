// The dive designer: given a body, a twist-starting shape change and a requested dive (m
// somersaults, n twists, flight time T_air, forward or backward), finds the take-off angular
// momentum l and the stage timings tau1..tau5 of Dullin & Tong, "Twisting Somersault", sections
// 3-4, so that the dive ends in a pure somersault with exactly m somersaults and n twists at
// t = T_air.
//
// The designer is an application of the simulator: the kick model and the master formula
// (Corollaries of sections 3 and 4) give the starting guess, salto::Simulate gives the exact
// end state, and a shooting method (MINPACK's Levenberg-Marquardt and hybrid method on the
// stage-3 and stage-4 durations, Boost.Math's TOMS 748 on l) makes it exact. docs/design.md explains the method, its conditions and its limits.
#pragma once

#include <numbers>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "salto/body.hpp"
#include "salto/dive.hpp"
#include "salto/motion.hpp"
#include "salto/simulate.hpp"

namespace salto::design {

/// One coordinate of the twist-starting shape change: stage 2 takes it from `from` to `to`
/// (rad), stage 4 brings it back. With from == to the coordinate is held at that angle for the
/// whole flight (for example the left arm overhead). Coordinates not listed hold 0.
struct ShapeChange {
  std::string coordinate;  ///< the body's coordinate (BodyModel::FindCoordinate)
  double from = 0;         ///< rad, the angle in the somersault shape (stages 1 and 5)
  double to = 0;           ///< rad, the angle in the twisting shape (stage 3)
};

/// One move of a technique's action (the twist-starting action of stage 2 or the
/// twist-stopping action of stage 4): `coordinate` goes from the angle it has then to `to` (rad)
/// during [at, at + duration] s, counted from the start of the action. Moves of different
/// coordinates may overlap (both arms at once, an arm and then the hips); moves of one
/// coordinate follow each other (an elbow bent and straightened again).
struct ActionMove {
  std::string coordinate;              ///< the body's coordinate that moves
  double to = 0;                       ///< rad, the angle at the end of the move
  double at = 0;                       ///< s, start of the move within its action (>= 0)
  double duration = 0.25;              ///< s, (0, 10]
  Profile profile = Profile::kCosine;  ///< the move's time profile (motion.hpp)
};

/// How the diver starts and stops the twist (docs/design.md, "Techniques"):
///   - the somersault shape S0 of stages 1 and 5: every `from` angle of `changes` (a held
///     coordinate has from == to: the left arm overhead, the hips piked), other coordinates 0;
///   - the twist-starting action (stage 2): the `changes` that move (from != to), all at the
///     start of the action for `move_time` with `profile` (the paper's one move), together with
///     the moves of `start`, in sequence or overlapping; it ends in the twisting shape S1 of
///     stage 3 and lasts until its last move ends (tau2);
///   - the twist-stopping action (stage 4), from S1 back to S0: the moves of `stop`, or, when
///     `stop` is empty, the start action mirrored in time (each move reversed, the last first);
///   - a contact twist: the take-off momentum tilted off the somersault axis by `contact_tilt`
///     (rad, towards +z of the body), L_B(0) = l (0, +-cos c, sin c), alone (no start moves, a
///     stop action to end it) or with an aerial start action. It twists from take-off: the
///     designer puts no pure somersault before it (tau1 = 0 whatever the split), and the
///     take-off shape (the `from` angles) need not be the landing one: the stop action may end
///     in another shape, which the pure somersault of stage 5 holds (it must have y principal).
/// The one-move technique of the paper is `changes` alone: start and stop empty, no tilt.
/// Durations and starts of an action are scaled together when its length is solved for
/// (ReturnTiming::kAdjust scales the stop action to tau4).
struct Technique {
  /// The somersault shape (every `from`) and the one move to the twisting shape (`to`)
  std::vector<ShapeChange> changes;
  double move_time = 0.25;  ///< s, the duration of the moves of `changes` (tau2 of one move)
  Profile profile = Profile::kCosine;  ///< the time profile of the moves of `changes`
  std::vector<ActionMove> start{};     ///< more moves of the twist-starting action
  std::vector<ActionMove> stop{};      ///< the twist-stopping action; empty: the start mirrored
  double contact_tilt = 0;             ///< rad, |c| < pi / 2; 0: the momentum along the axis

  /// True when the technique fits `body`: known coordinates (named once in `changes`), finite
  /// angles, positive finite times, no two moves of one coordinate at once, something that
  /// starts a twist (a changing coordinate, a start move, or a contact tilt), and a stop action
  /// that ends in the somersault shape. Otherwise false with the reason in *error.
  bool IsValid(const BodyModel& body, std::string* error) const;

  /// s, the length of the start action (tau2): the end of its last move, 0 without moves.
  /// Assumes IsValid.
  double StartDuration() const;
  /// s, the length of the stop action at its own timing (tau4 with the mirror return).
  double StopDuration() const;
  /// True when the stop action is given (`stop` not empty), not the start mirrored.
  bool HasOwnStop() const { return !stop.empty(); }
};

/// The one_arm_diver preset's technique (the paper's): right_arm_abduction from pi (overhead)
/// to 0 (down at the side) in `move_time`, back up in stage 4.
Technique OneArmTechnique(double move_time = 0.25);

/// The human preset's technique, the same one-arm action on the whole body: both shoulders
/// abducted to pi (arms overhead, layout), right_shoulder_abduction from pi to 0 and back, the
/// left arm held overhead. The human's feet point forward, which breaks the front-back symmetry
/// the mirror-image return relies on, so the designer adjusts tau4 (ReturnTiming::kAuto).
Technique HumanTechnique(double move_time = 0.25);

/// The somersault shapes a human can hold between the twists: straight (layout), piked (both
/// hip_flexion at kPikeHipFlexion) or tucked (hips at kTuckHipFlexion, knees at
/// kTuckKneeFlexion), inside the ranges docs/bodies.md gives for the human preset (pike
/// 100-120 deg; tuck hips ~120 deg, knees ~130 deg).
enum class BodyPosition { kStraight, kPike, kTuck };
inline constexpr double kPikeHipFlexion = 110 * std::numbers::pi / 180;   ///< rad (110 deg)
inline constexpr double kTuckHipFlexion = 120 * std::numbers::pi / 180;   ///< rad (120 deg)
inline constexpr double kTuckKneeFlexion = 130 * std::numbers::pi / 180;  ///< rad (130 deg)

/// The human technique in a somersault position: the somersault shape is piked or tucked with
/// the arms overhead, the start action opens the hips (and knees) to straight while the right
/// arm comes down, the stop action (the start mirrored) closes them again while the arm goes
/// up. kStraight is HumanTechnique.
Technique HumanTechniqueIn(BodyPosition position, double move_time = 0.25);

/// A technique as the fronts (salto design/scan, the Python designer) take it: `base` is a
/// preset's own technique (empty changes for a body from a dive file); `moves`, when given,
/// replace base's changes; `held_from`, the motion of the dive file the body came from (or
/// null), holds every coordinate the moves do not name at its angle at t = 0. move_time (s) and
/// profile are set; the result is not checked (Technique::Check).
Technique ComposeTechnique(const BodyModel& body, const Technique& base,
                           const std::vector<ShapeChange>& moves, const Motion* held_from,
                           double move_time, Profile profile);

/// Which way the body somersaults: the sign of the take-off angular momentum along body y.
/// World Aquatics forward and inward dives are kForward, back and reverse dives kBackward
/// (DiveCode::SomersaultSign).
enum class SomersaultDirection {
  kForward,   ///< L_B(0) = (0, l, 0), l > 0: about +y, the head moving forward (+x)
  kBackward,  ///< L_B(0) = (0, -l, 0): about -y, the head moving backward
};

/// The requested dive.
struct Target {
  double somersaults = 1.5;  ///< m, turns about the momentum axis (> 0)
  int twists = 1;            ///< n, whole twists (>= 0); 0 is a pure somersault without moves
  double flight_time = 1.7;  ///< T_air, s (> 0)
  /// Half a twist (pi about the long axis) more than `twists`: 1.5 twists are {twists = 1,
  /// plus_half_twist = true}. After an odd number of half twists the body faces the other way,
  /// and the move back, stage 2 reversed, tilts it further instead of back (docs/design.md,
  /// "Dive codes"): with the mirror return the designer refuses it (DesignError kUnreachable,
  /// with the angle by which the move back misses the axis); a technique with its own stop
  /// action (Technique::stop) is solved for it like whole twists.
  bool plus_half_twist = false;
  /// Forward or backward: the sign of L_B(0) along body y.
  SomersaultDirection direction = SomersaultDirection::kForward;

  /// The twists in half turns: 2 twists + 1 with plus_half_twist.
  int half_twists() const { return 2 * twists + (plus_half_twist ? 1 : 0); }
};

/// How the second move (stage 4) is timed.
enum class ReturnTiming {
  /// Stage 4 is stage 2 reversed, tau4 = tau2. For a body symmetric under x -> -x (front-back:
  /// the one_arm_diver) the momentum then returns onto the somersault axis with one scalar
  /// condition on tau3. Otherwise that condition cannot be met exactly: DesignError kAsymmetric.
  kMirror,
  /// tau4 is solved for as well (two conditions, L_x = L_z = 0, on tau3 and tau4).
  kAdjust,
  /// kMirror when it reaches the axis, else kAdjust.
  kAuto,
};

/// A return timing's name (as on the command line, --return, and in Python) and what it is.
struct ReturnTimingInfo {
  ReturnTiming timing;      ///< the timing
  const char* name;         ///< e.g. "auto"
  const char* description;  ///< e.g. "mirror where it reaches the axis, else adjust"
};
/// Every return timing, the default (auto) first.
std::span<const ReturnTimingInfo> ReturnTimings();
/// The name of a return timing ("auto", "mirror", "adjust").
const char* ReturnTimingName(ReturnTiming timing);
/// The return timing of a name, or nullopt.
std::optional<ReturnTiming> ReturnTimingNamed(std::string_view name);

/// Options of DesignDive and of the scan.
struct DesignOptions {
  /// tau1 = split * (tau1 + tau5): the share of the pure somersault done before the twist.
  /// Only the sum changes the end state; 0 (the default, as in the paper's figures) starts
  /// the twist at take-off and ends with all of the pure somersault.
  double split = 0;
  /// How stage 4 is timed: its mirror of stage 2, solved for, or the mirror where it lands.
  ReturnTiming return_timing = ReturnTiming::kAuto;
  /// Integration settings of the shooting runs. Tighter than Simulate's default so the design
  /// carries margin when checked with the defaults.
  SimulateOptions shooting = [] {
    SimulateOptions o;
    o.rtol = 1e-12;
    return o;
  }();
  /// The momentum counts as back on the somersault axis when |(L_x, L_z)| / l is below this
  /// after stage 4 (an angle, rad). Well above the integration noise of the shooting runs
  /// (~1e-14), far below the 1e-6 rad a designed dive promises.
  double axis_tolerance = 1e-11;
  /// The somersault condition holds when the somersault angle misses 2 pi m by less (rad).
  double somersault_tolerance = 1e-10;
  /// Iteration limits of the inner (timing) and outer (momentum) solves.
  int max_iterations = 60;
  /// Refuse (DesignError kBadRequest, with the angle and the range in degrees) a technique that
  /// takes a coordinate outside its range of motion (joint_ranges.hpp: OutsideRangesOfMotion;
  /// coordinates without a known range are not checked). Off by default in the library (the
  /// optimiser bounds its own candidates); on in `salto design`, `salto scan` and
  /// salto.design unless asked otherwise.
  bool within_ranges = false;

  /// True when the options are in range; otherwise false with a reason in *error.
  bool IsValid(std::string* error) const;
};

/// Stage durations, s: 1 pure somersault, 2 the move, 3 twisting, 4 the move back, 5 pure
/// somersault.
struct Timings {
  double tau1 = 0;  ///< s, pure somersault before the twist
  double tau2 = 0;  ///< s, the twist-starting action
  double tau3 = 0;  ///< s, twisting in the twisting shape
  double tau4 = 0;  ///< s, the twist-stopping action
  double tau5 = 0;  ///< s, pure somersault after it, to the entry
  /// T_air = tau1 + ... + tau5, s.
  double flight_time() const { return tau1 + tau2 + tau3 + tau4 + tau5; }
};

/// The kick model (section 3): the shape change as an instantaneous rotation of L_B. All
/// quantities are for l = 1 (kg m^2/s); they scale as E ~ l^2, T ~ 1/l, angles not at all.
struct KickEstimate {
  double tilt = 0;                ///< angle the kick turns L_B away from +y, rad
  double somersault_inertia = 0;  ///< I_yy of the somersault shape S0, kg m^2
  /// I_yy of the twisting shape S1, kg m^2: well above somersault_inertia when the start action
  /// opens a pike or tuck to twist
  double twisting_shape_inertia = 0;
  double e_s = 0;          ///< E_s / l^2 = 1 / (2 I_yy), 1/(kg m^2)
  double e_t = 0;          ///< E_t / l^2 after the kick, with the inertia of S1
  double period = 0;       ///< l T_t, the twist period times l (kg m^2)
  double solid_angle = 0;  ///< S of the stage-3 orbit relative to its equator, sr
  double rotation = 0;     ///< somersault per twist, 2 E_t T_t / l - S, rad
  bool twisting = false;   ///< the stage-3 orbit circles the smallest principal axis
};

/// The kick model of the technique on the body (independent of l). Throws DesignError for a
/// technique that does not fit the body.
KickEstimate EstimateKick(const BodyModel& body, const Technique& technique);

/// The twisting core of a dive at one l: stages 2-4 with tau1 = tau5 = 0 (the paper's "pure
/// twisting somersault" timing), with tau3 (and tau4 when adjusted) solved so that L_B is back
/// on the somersault axis after stage 4 with n twists done.
struct TwistCore {
  double l = 0;           ///< kg m^2/s, |L_B| (the direction is the caller's)
  int twists = 0;         ///< n, whole twists (half_twists / 2 rounded down)
  int half_twists = 0;    ///< the twists in half turns
  double tau2 = 0;        ///< s, the start action (Technique::StartDuration)
  double tau3 = 0;        ///< s, the twisting stage
  double tau4 = 0;        ///< s, the stop action (tau2 when mirrored and not adjusted)
  double somersault = 0;  ///< somersault angle at the end of stage 4, rad
  double twist = 0;       ///< twist done by then, rad (2 pi n up to its sign)
  double off_axis = 0;    ///< |(L_x, L_z)| / l there, rad
  Eigen::Vector3d L_after_move = Eigen::Vector3d::Zero();  ///< L_B after stage 2
  double twist_period = 0;       ///< closed-form period of the stage-3 orbit, s
  double solid_angle = 0;        ///< closed-form S of the stage-3 orbit, sr
  bool return_adjusted = false;  ///< tau4 was solved for (kAdjust, or kAuto on an asymmetric body)
  int simulations = 0;           ///< simulator runs used

  /// Pure somersault (tau1 + tau5) needed to make `somersaults` turns in all, s; negative when
  /// the core alone already makes more.
  double PureSomersaultTime(double somersaults, double somersault_inertia) const;
};

/// Everything that can go wrong, each with a message that says why in numbers.
class DesignError : public std::runtime_error {
 public:
  /// What went wrong.
  enum class Kind {
    kBadRequest,  ///< invalid target, technique or options
    kNotSteady,   ///< y is not a principal axis of the somersault shape
    kNoTwist,     ///< the shape change does not start a twisting orbit
    /// no l reaches the target: with n twists the body makes more than m somersaults at every
    /// l, or an odd number of half twists, which the move back cannot stop on the axis
    kUnreachable,
    kFlightTooShort,  ///< n twists with m somersaults need a longer flight
    kAsymmetric,      ///< kMirror on a body without the front-back symmetry
    kNoConvergence,   ///< the shooting did not converge
  };
  /// An error of `kind` with the message `what` (the reason, in numbers).
  DesignError(Kind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
  /// What went wrong.
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

/// The message a front shows for a DesignError: the reason, prefixed "no such dive: " where the
/// request was valid but no dive meets it, or "the design did not converge: ".
std::string Describe(const DesignError& error);

/// Solves the twisting core at momentum l > 0 (L_B(0) = (0, l, 0), or (0, -l, 0) backward) for
/// n >= 1 twists. Throws DesignError (kNoTwist when the move starts no twisting orbit at this l
/// or n twists do not fit: tau3 would be negative; kAsymmetric, kNoConvergence).
TwistCore SolveTwistCore(const BodyModel& body, const Technique& technique, int twists, double l,
                         const DesignOptions& options = {},
                         SomersaultDirection direction = SomersaultDirection::kForward);

/// SolveTwistCore for a number of half twists (odd ones need a technique with its own stop
/// action to end on the axis; with the mirror return the solve does not converge).
TwistCore SolveTwistCoreHalfTwists(const BodyModel& body, const Technique& technique,
                                   int half_twists, double l, const DesignOptions& options = {},
                                   SomersaultDirection direction = SomersaultDirection::kForward);

/// Terms of the paper's final corollary (master formula),
///   2 pi m + n S - S_- = T_air 2 E_s / l + 2 tau2 (E2 - E_s) / l + 2 tau4 (E4 - E_s) / l
///                        + 2 tau3 (E_t - E_s) / l,
/// evaluated on the designed dive: energies from the simulated stages (mean of L.Omega / 2),
/// S from the closed-form Euler top of stage 3, and S_- as what closes the formula.
struct MasterFormulaTerms {
  double E_s = 0;      ///< J, pure somersault, l^2 / (2 I_yy)
  double E2_mean = 0;  ///< J, mean energy of stage 2
  double E_t = 0;      ///< J, stage 3
  double E4_mean = 0;  ///< J, mean energy of stage 4
  double S = 0;        ///< sr, stage-3 orbit relative to its equator
  double S_minus = 0;  ///< sr, the triangle correction
  double dynamic = 0;  ///< rad, the right-hand side (total dynamic phase)
};

/// A designed dive.
struct Design {
  /// A design of the dive `d` (the other fields are filled by DesignDive).
  explicit Design(Dive d) : dive(std::move(d)) {}
  Dive dive;      ///< self-contained: body, motion with explicit moves, L0_B, duration
  Target target;  ///< what was asked for
  double l = 0;   ///< kg m^2/s, |L_B(0)|: (0, l, 0), (0, -l, 0) backward, tilted by a contact tilt
  Timings timings;               ///< the stage durations found
  bool return_adjusted = false;  ///< tau4 differs from tau2 (see ReturnTiming)
  KickEstimate kick;             ///< the kick model of the technique
  double kick_l = 0;             ///< the kick model's l for the target (the starting guess)
  MasterFormulaTerms terms;      ///< n >= 1 only
  /// The designed dive simulated with SimulateOptions{} (what `salto simulate` does).
  SimulationResult check;
  double somersault_error = 0;  ///< check somersault - 2 pi m, rad
  /// |twist done in the check| - 2 pi n, rad. The twist done is the final twist angle less the
  /// initial one: a backward dive starts at twist pi, since the frame W' of the angles
  /// (orientation.hpp) has y' along l_W = -y_W and so x' = -x_W.
  double twist_error = 0;
  double off_axis = 0;  ///< |(L_x, L_z)| / l at the end of the check, rad
  int simulations = 0;  ///< simulator runs used by the design
};

/// The dive with this body, technique, momentum l > 0 (kg m^2/s, L_B(0) = (0, l, 0), or
/// (0, -l, 0) backward, tilted by the technique's contact tilt) and timings: the start action
/// at tau1 scaled to last tau2 (its own length is Technique::StartDuration), the stop action at
/// tau1 + tau2 + tau3 scaled to tau4; no moves when tau2 = tau4 = 0 (a pure somersault).
/// `name` labels the dive.
Dive BuildDive(const BodyModel& body, const Technique& technique, double l, const Timings& timings,
               const std::string& name,
               SomersaultDirection direction = SomersaultDirection::kForward);

/// Designs the dive: see the file comment. Throws DesignError with the reason in numbers when
/// no such dive exists (kUnreachable, kFlightTooShort, ...).
Design DesignDive(const BodyModel& body, const Technique& technique, const Target& target,
                  const DesignOptions& options = {});

/// Smallest flight time for n >= 1 twists with m somersaults: the pure twisting somersault
/// (tau1 = tau5 = 0) and its momentum. Throws DesignError kUnreachable when no l reaches m.
struct MinimumFlight {
  double l = 0;            ///< kg m^2/s, the largest feasible momentum
  double flight_time = 0;  ///< s
  /// What ends the curve T_air(l) at `l`.
  enum class Limit {
    kPureTwisting,  ///< tau1 + tau5 reaches 0: the pure twisting somersault
    /// n twists stop fitting (tau3 -> 0: the two moves alone twist n turns) before the core
    /// reaches m somersaults; the shortest flight keeps some pure somersault
    kTwistsStopFitting,
    /// the timing solve stops converging above l (an asymmetric body at large l: no tau4
    /// brings L_B back onto the axis); shorter flights may exist beyond it
    kSolverLimit,
  };
  Limit limit = Limit::kPureTwisting;  ///< what ends the curve there
  TwistCore core;                      ///< the twisting core at `l`

  /// Where the shortest flight lies, for messages: "at l = 17.82 kg m^2/s, the pure twisting
  /// somersault (tau1 = tau5 = 0)", or the reason of the other limits.
  std::string Where() const;
};
MinimumFlight FindMinimumFlight(const BodyModel& body, const Technique& technique,
                                double somersaults, int twists, const DesignOptions& options = {},
                                SomersaultDirection direction = SomersaultDirection::kForward);

/// FindMinimumFlight for a number of half twists (>= 1). An odd number needs a technique with
/// its own stop action (Technique::stop): with the mirrored stop no timing returns L_B onto the
/// axis (DesignError kNoConvergence).
MinimumFlight FindMinimumFlightHalfTwists(
    const BodyModel& body, const Technique& technique, double somersaults, int half_twists,
    const DesignOptions& options = {},
    SomersaultDirection direction = SomersaultDirection::kForward);

}  // namespace salto::design
