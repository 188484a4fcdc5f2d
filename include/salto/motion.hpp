// Prescribed shape motion: every coordinate's angle and rate as exact functions of time.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "salto/body.hpp"

namespace salto {

/// Time profile of a move; s = (t - at) / duration in [0, 1].
enum class Profile {
  kCosine,   ///< q0 + (q1 - q0) (1 - cos(pi s)) / 2: zero rate at both ends
  kQuintic,  ///< minimum jerk q0 + (q1 - q0) s^3 (10 - 15 s + 6 s^2): zero rate and acceleration
  kLinear,   ///< constant rate: the shape velocity jumps at both ends
};

/// A profile's name (as in dive files, the command line and Python) and what it is.
struct ProfileInfo {
  Profile profile;          ///< the profile named
  const char* name;         ///< e.g. "cosine"
  const char* description;  ///< e.g. "zero rate at both ends"
};
/// Every profile, the default (cosine) first.
std::span<const ProfileInfo> Profiles();
/// The name of a profile ("cosine", "quintic", "linear").
const char* ProfileName(Profile profile);
/// The profile of a name, or nullopt.
std::optional<Profile> ProfileNamed(std::string_view name);

/// One move of a coordinate from its current angle to `to` (rad) during [at, at + duration] (s).
struct Move {
  double at = 0;                       ///< start time, s after take-off (t = 0)
  double duration = 0;                 ///< s, > 0
  double to = 0;                       ///< angle at the end of the move, rad
  Profile profile = Profile::kCosine;  ///< how the angle goes from its start value to `to`
};

/// One move of a coordinate as a function of time: from `from` (rad) at `at` (s) to `to` at
/// `at + duration`.
struct MovePiece {
  /// \var at
  /// Start time of the move, s after take-off (t = 0).
  /// \var duration
  /// Duration of the move, s, > 0.
  /// \var from
  /// Angle at the start of the move, rad.
  /// \var to
  /// Angle at the end of the move, rad.
  double at = 0, duration = 1, from = 0, to = 0;
  Profile profile = Profile::kCosine;  ///< time profile of the move

  /// Angle (rad) and rate (rad/s) at time t, with s = (t - at) / duration clamped to [0, 1]
  /// (at the ends, the rates inside the move).
  void Evaluate(double t, double* q, double* qdot) const;
  /// Evaluate at the n times t[i], into q[i] and qdot[i]: the same values, computed together so
  /// that the independent evaluations overlap in the processor.
  void Evaluate(const double* t, int n, double* q, double* qdot) const;
  /// The profile's progress f(s) in [0, 1] and df/ds at time t, s as in Evaluate, which is
  /// q = from + (to - from) f and qdot = (to - from) df / duration: moves of the same timing
  /// and profile share them.
  void Progress(double t, double* f, double* df) const;
  /// Progress at the n times t[i], into f[i] and df[i] (the same values, computed together).
  void Progress(const double* t, int n, double* f, double* df) const;
  /// Angle (rad) and rate (rad/s) at progress f and df/ds (Evaluate is Progress, then this).
  void AtProgress(double f, double df, double* q, double* qdot) const {
    const double span = to - from;
    *q = from + span * f;
    *qdot = span * df / duration;
  }
  /// Same start, duration and profile: the same Progress at every time.
  bool SameTiming(const MovePiece& other) const {
    return at == other.at && duration == other.duration && profile == other.profile;
  }
};

/// A measured coordinate between two knots of its table: the cubic of the spline there,
/// q(t) = c0 + c1 tau + c2 tau^2 + c3 tau^3 with tau = t - t0 (rad, t in s).
struct CubicPiece {
  double t0 = 0;  ///< s, the knot the powers are taken about
  double c0 = 0;  ///< rad, the angle at t0
  double c1 = 0;  ///< rad/s, the rate at t0
  double c2 = 0;  ///< rad/s^2, half the angular acceleration at t0
  double c3 = 0;  ///< rad/s^3, a sixth of the third derivative
  /// Angle (rad) and rate (rad/s) at time t (s), by Horner's rule.
  void Evaluate(double t, double* q, double* qdot) const {
    const double tau = t - t0;
    *q = ((c3 * tau + c2) * tau + c1) * tau + c0;
    *qdot = (3 * c3 * tau + 2 * c2) * tau + c1;
  }
};

/// Measured angles of one coordinate (motion capture, digitised video): strictly increasing
/// times (s) and angles (rad), at least 2 points. Interpolated by a not-a-knot cubic spline (a
/// natural one for fewer than 4 points), C2 inside the table; outside it the angle holds its end
/// value with zero rate.
struct SampledAngles {
  std::vector<double> t;      ///< sample times, s after take-off, strictly increasing
  std::vector<double> angle;  ///< the angle at each time, rad (as many as `t`)
};

/// The motion of one coordinate: either a start angle with moves, or measured angles.
struct CoordinateMotionSpec {
  std::string coordinate;   ///< name of a model coordinate
  double start = 0;         ///< rad, angle before the first move
  std::vector<Move> moves;  ///< time-ordered, non-overlapping
  bool sampled = false;     ///< true: follow `samples` instead of start/moves
  SampledAngles samples;    ///< measured angles, used when `sampled`
};

/// Thrown by Motion::Build. `entry` indexes the offending spec (or -1), `move` the move within it
/// (or -1), `field` names the key ("to", "duration", "at", "coordinate", "samples").
class MotionError : public std::invalid_argument {
 public:
  /// An error in spec `entry` (or -1), move `move` of it (or -1), key `field`; what() is
  /// `what`, the whole message.
  MotionError(int entry, int move, std::string field, const std::string& what)
      : std::invalid_argument(what), entry_(entry), move_(move), field_(std::move(field)) {}
  /// Index of the offending CoordinateMotionSpec in the list given to Build, or -1.
  int entry() const { return entry_; }
  /// Index of the offending move within that spec's `moves`, or -1.
  int move() const { return move_; }
  /// The offending key: "to", "duration", "at", "coordinate" or "samples".
  const std::string& field() const { return field_; }

 private:
  int entry_, move_;
  std::string field_;
};

class CubicSpline;  // detail of measured angles, defined in src/detail/

/// The validated motion of all coordinates of one model; coordinates without a spec hold 0.
/// Immutable and thread-safe to evaluate.
class Motion {
 public:
  /// Two times a and b with |a - b| <= kStopTolerance max(|a|, |b|) are the same time (8 ulps:
  /// 1.8e-15 s near 1 s) for every corner of the motion: move starts and ends, ends of tables.
  /// Decimal times are not exact in binary: a move at 0.3 s lasting 0.58 s ends at
  /// 0.8799999999999999 s, one ulp before a flight of 0.88 s, and 0.1 + 0.2 is
  /// 0.30000000000000004; such near misses must not make stages of 1e-16 s, nor one-sided limits
  /// that differ from those of the merged stop.
  static constexpr double kStopTolerance = 8 * std::numeric_limits<double>::epsilon();

  /// Validates the specs against `model`: known coordinate names, each named once, finite
  /// values, positive durations, moves in time order and not overlapping (a move may start at
  /// the same time, within kStopTolerance, as the previous one ends: 0.1 + 0.2, then 0.3),
  /// sample times strictly increasing. Throws MotionError.
  static Motion Build(const BodyModel& model, const std::vector<CoordinateMotionSpec>& specs);
  /// A motion that holds every coordinate at 0.
  static Motion Rigid(const BodyModel& model) { return Build(model, {}); }

  /// Copies share the immutable splines of the measured angles.
  Motion(const Motion&) = default;
  /// Moves; the moved-from motion may only be assigned to or destroyed.
  Motion(Motion&&) = default;
  /// Copy assignment; the copy shares the immutable splines of the measured angles.
  Motion& operator=(const Motion&) = default;
  /// Move assignment; the moved-from motion may only be assigned to or destroyed.
  Motion& operator=(Motion&&) = default;
  ~Motion();

  /// Number of coordinates, that of the model the motion was built for.
  int num_coordinates() const { return static_cast<int>(per_coordinate_.size()); }

  /// Which one-sided limit to take where a rate jumps (at the ends of linear moves and tables).
  enum class Side { kRight, kLeft };

  /// Angles q (rad) and rates qdot (rad/s) of all coordinates at time t (s). At a breakpoint the
  /// rate is the one-sided limit `side`: an integrator working on [t0, t1] asks for the right
  /// limit at t0 and the left limit at t1. A corner the same as t within kStopTolerance counts
  /// as at t. Both arrays hold num_coordinates().
  void Evaluate(double t, double* q, double* qdot, Side side = Side::kRight) const;

  /// The same for the listed coordinates only: writes q[i] and qdot[i] for each i in
  /// `coordinates` and leaves the other entries alone (the right-hand side updates only what
  /// moves during its interval).
  void Evaluate(double t, std::span<const int> coordinates, double* q, double* qdot,
                Side side = Side::kRight) const;

  /// The move of coordinate i that spans [t0, t1], for an interval between consecutive
  /// breakpoints during which the coordinate moves (MovesDuring): Evaluate of that piece is
  /// Evaluate of the motion on the interval, with the one-sided rates inside it. nullopt when the
  /// coordinate follows measured angles or does not move then.
  std::optional<MovePiece> MoveDuring(int i, double t0, double t1) const;

  /// The cubic that measured coordinate i follows on [t0, t1], an interval between consecutive
  /// knots and breakpoints (Knots, Breakpoints): the spline's piece that holds the interval's
  /// midpoint (constant outside the table); nullopt for a coordinate without a table.
  std::optional<CubicPiece> SampledPieceDuring(int i, double t0, double t1) const;

  /// True when coordinate i is changing somewhere in the open interval (t0, t1), for longer
  /// than kStopTolerance at either end (as Evaluate sees it).
  bool MovesDuring(int i, double t0, double t1) const;

  /// Sorted distinct times in (t0, t1) where some coordinate's motion is not smooth: move
  /// starts and ends, ends of sampled tables. The integrator stops there. Times the same within
  /// kStopTolerance count once (the earliest is kept), and those the same as t0 or t1 not at
  /// all, so that no two stops (nor a stop and an end) are the same time.
  std::vector<double> Breakpoints(double t0, double t1) const;

  /// Sorted distinct interior knots of measured tables in (t0, t1): the spline is C2 there but
  /// its third derivative jumps, so a high-order integrator steps exactly onto them. Merged
  /// like Breakpoints: none the same, within kStopTolerance, as another or as t0 or t1.
  std::vector<double> Knots(double t0, double t1) const;

  /// The specs this motion was built from (for writing files).
  const std::vector<CoordinateMotionSpec>& specs() const { return specs_; }

 private:
  struct Track {
    double start = 0;
    std::vector<Move> moves;
    std::vector<double> move_start_angle;  // angle at each move's start
    std::shared_ptr<const CubicSpline> spline;
  };
  Motion() = default;
  static void EvaluateTrack(const Track& track, double t, Side side, double* q, double* qdot);
  std::vector<Track> per_coordinate_;
  std::vector<CoordinateMotionSpec> specs_;
  std::vector<int> spec_of_;  // per coordinate: index of its spec, or -1
};

}  // namespace salto
