// The technique optimiser: which shape change makes the most twists in m somersaults and a
// flight of T_air seconds, or makes n twists with the least tilt, angular momentum, effort or
// expected entry error under timing errors.
//
// The free parameters describe a designer Technique (designer.hpp): the angle every free
// coordinate moves to (`to`, within its joint range), the angle a left-right pair of free
// coordinates starts from (`from`, shared so that the somersault shape stays symmetric), the
// move time (at least a settable minimum) and, for the robust objective, the split (where the
// twist starts). For each candidate the designer solves the constraints (m somersaults, n
// twists, the entry on the somersault axis, the flight time) for l and the stage timings; a
// candidate it refuses (DesignError) is infeasible. The search is a deterministic global stage
// (quasi-random points of the parameter box) followed by local NLopt runs (BOBYQA) from the
// best points, all on several threads with results independent of the thread count.
// docs/optimise.md explains the method, the objectives and the published comparisons.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "salto/body.hpp"
#include "salto/design/designer.hpp"
#include "salto/design/joint_ranges.hpp"
#include "salto/design/timing_errors.hpp"
#include "salto/parallel.hpp"

namespace salto::design {

/// A joint range, rad.
struct JointRange {
  double lo = 0;  ///< rad, the lower end
  double hi = 0;  ///< rad, the upper end (>= lo)
};

/// A default joint range by the coordinate name's ending: the range of motion of
/// joint_ranges.hpp, the one table of docs/optimise.md ("Joint ranges").
using JointRangeInfo = RangeOfMotion;
/// Every default range: RangesOfMotion().
inline std::span<const JointRangeInfo> DefaultJointRanges() { return RangesOfMotion(); }
/// The default range of a coordinate by its name's ending (RangeOfMotionOf) in rad, or nullopt.
std::optional<JointRange> DefaultJointRange(std::string_view coordinate);

/// What the optimiser optimises.
enum class Objective {
  kTwists,      ///< the most whole twists that land in the flight (then the least minimum flight)
  kTilt,        ///< the least largest tilt over the flight, rad (fixed n)
  kMomentum,    ///< the least take-off angular momentum l, kg m^2/s (fixed n)
  kEffort,      ///< the least sum over moving coordinates of int (dq/dt)^2 dt, rad^2/s (fixed n)
  kEntryError,  ///< the least expected entry error under timing errors, rad (fixed n)
};
/// An objective's name ("twists", "tilt", "momentum", "effort", "entry_error").
const char* ObjectiveName(Objective objective);
/// The objective of a name (as ObjectiveName gives it), or nullopt.
std::optional<Objective> ObjectiveNamed(std::string_view name);

/// How the free coordinates' moves are timed.
enum class MoveTiming {
  /// One move time for all (Technique::move_time, the parameter "move_time"): every free
  /// coordinate starts at the start of the action and moves for as long (the paper's one move).
  kShared,
  /// Each free coordinate's move its own (Technique::start, ActionMove): a duration
  /// ("COORD.duration", min_move_time .. max_move_time) and, for every free coordinate after
  /// the first, a start relative to the first one's ("COORD.at", -max_move_time ..
  /// max_move_time); the action starts with its earliest move. The stop action is the start
  /// mirrored in time. The shared timing's optimum is searched first and added to the global
  /// points of every later stage.
  kEach,
};
/// A move timing's name ("shared", "each").
const char* MoveTimingName(MoveTiming timing);
/// The move timing of a name (as MoveTimingName gives it), or nullopt.
std::optional<MoveTiming> MoveTimingNamed(std::string_view name);

/// The options of Optimise.
struct OptimiseOptions {
  Objective objective = Objective::kTwists;  ///< what to optimise
  /// m, n (for the fixed-n objectives), the flight time and the direction; for kTwists the
  /// twists are searched and target.twists is ignored. Odd half twists
  /// (Target::plus_half_twist) are valid options that Optimise refuses (kUnreachable): its
  /// techniques return with the start mirrored.
  Target target;
  /// The coordinates the optimiser moves (at least one); the others keep the base technique.
  std::vector<std::string> free;
  /// Joint ranges replacing the defaults, by coordinate, rad.
  std::vector<std::pair<std::string, JointRange>> bounds;
  double min_move_time = 0.2;  ///< s, the shortest move (every move's duration with kEach)
  double max_move_time = 0.5;  ///< s, the longest move
  MoveTiming move_timing = MoveTiming::kShared;  ///< one move time, or each move's own
  /// With kTwists: the technique for the largest n minimises the expected entry error under
  /// timing errors of this standard deviation (s) instead of the minimum flight; 0: off. For
  /// kEntryError, the size of the errors (> 0).
  double robust_sigma = 0;
  int robust_samples = 32;     ///< Monte Carlo samples per candidate (the same draws for all)
  std::uint64_t seed = 1;      ///< of the global points and the Monte Carlo
  int global_points = 0;       ///< points of the global stage; 0: 8 (d + 1) for d parameters
  int local_starts = 2;        ///< local runs, from the best distinct global points
  int local_evaluations = 80;  ///< evaluation budget of each local run
  double xtol = 1e-4;          ///< local stop: parameter step, as a share of each range
  int max_twists = 12;         ///< kTwists searches n = 1 .. max_twists
  /// The designer's options for every candidate. design.split is the split, except where the
  /// split is a free parameter (kEntryError, kTwists with robust_sigma): there it is the start.
  DesignOptions design;

  /// True when the options fit the body and the base technique: known, distinct free
  /// coordinates with a range (default or given; base angles outside it are clamped), bounds
  /// only for free coordinates, a valid target, move times 0 < min <= max <= 2 s, and so on;
  /// otherwise false with the reason in *error.
  bool IsValid(const BodyModel& body, const Technique& base, std::string* error) const;
};

/// One free parameter, in the units of its kind.
struct OptimiseParameter {
  /// "right_shoulder_abduction.to", "shoulder_abduction.from", "move_time", and with
  /// MoveTiming::kEach "right_shoulder_abduction.duration", "left_shoulder_abduction.at"
  std::string name;
  double lo = 0;             ///< the lower end of its range, in `unit`
  double hi = 0;             ///< the upper end of its range, in `unit`
  double value = 0;          ///< the value, in `unit`
  const char* unit = "rad";  ///< "rad" for angles, "s" for times, "share" for split
};

/// One evaluation of the objective.
struct OptimiseEvaluation {
  /// "kick" (kTwists: the kick model's somersaults per twist, no simulation), "min_flight"
  /// (kTwists: the minimum flight for n twists, s) or "design" (the objective of a dive
  /// designed at the flight time); with MoveTiming::kEach the search with the shared timing
  /// comes first, its stages named "shared_kick", "shared_min_flight", "shared_design"
  std::string stage;
  int twists = 0;         ///< n it was evaluated at (0 for "kick")
  bool local = false;     ///< in a local run (else the global stage)
  int run = -1;           ///< the local run, 0-based (-1 global)
  bool feasible = false;  ///< the designer made the dive
  double objective = 0;   ///< the objective (for kTwists the minimum flight, s); NaN infeasible
  double best = 0;        ///< the best feasible objective so far in this stage and n (NaN if none)
  std::vector<double> x;  ///< the parameters (OptimiseParameter units)
};

/// For kTwists, the best found at each n tried.
struct TwistsStep {
  int twists = 0;         ///< n
  double min_flight = 0;  ///< s, the best minimum flight found (NaN if none)
  bool lands = false;     ///< min_flight <= the flight time
  /// A technique that lands n twists was designed at the flight time (without robust_sigma the
  /// landing techniques are designed at T in order of min_flight until one succeeds; with
  /// robust_sigma, where the final stage designs, equal to lands).
  bool designed = false;
};

/// The optimum.
struct OptimiseResult {
  /// The result around its designed dive `d`; Optimise fills in the rest.
  explicit OptimiseResult(Design d) : design(std::move(d)) {}
  Design design;        ///< the designed dive of the best technique at the flight time
  Technique technique;  ///< the best technique
  double split = 0;     ///< the split of the design
  std::vector<OptimiseParameter> parameters;  ///< at the optimum
  Objective objective = Objective::kTwists;   ///< what was optimised, options.objective
  /// The objective at the optimum: for kTwists the minimum flight of the best technique for
  /// the largest n (s), or the expected entry error with robust_sigma.
  double value = 0;
  int evaluations = 0;                      ///< objective evaluations in all (history.size())
  std::vector<OptimiseEvaluation> history;  ///< every evaluation, in a fixed order
  std::vector<TwistsStep> twists_steps;     ///< kTwists: n tried, decreasing
  std::optional<TimingErrorResult> timing_errors;  ///< with a robust objective, at the optimum
};

/// Optimises the technique: see the file comment. `base` is the technique the free parameters
/// modify (a preset's, docs/design.md); its values, clamped to the ranges, are the first
/// global point. parallel.progress counts evaluations (the total is an estimate, raised as the
/// search goes on). The result is the same for every parallel.threads. Throws DesignError:
/// kBadRequest for invalid options (OptimiseOptions::IsValid's reason), kUnreachable for odd
/// half twists (target.plus_half_twist, with any objective; the message gives the designer's
/// refusal for the base technique with its numbers, before any search), kNoTwist when no
/// technique in the ranges starts a twisting orbit, kFlightTooShort when none lands (the
/// message gives the shortest flights found). With kTwists, an n whose landing techniques all
/// fail to design at the flight time gives way to n - 1 (TwistsStep::designed); the first such
/// failure is thrown only when no n designs.
OptimiseResult Optimise(const BodyModel& body, const Technique& base,
                        const OptimiseOptions& options, const ParallelOptions& parallel = {});

/// The effort of a technique whose actions last tau2 and tau4 (s): the integral of the squared
/// joint rates over both actions, rad^2/s. A move of an angle d over a duration D contributes
/// c_p d^2 / D (c_p = pi^2 / 8 cosine, 10 / 7 quintic, 1 linear); the moves of the start
/// action (`changes` over move_time and `start`) are scaled to last tau2 together, those of
/// the stop action (its own, or the start mirrored) to tau4. For `changes` alone this is
/// sum c_p (to - from)^2 (1 / tau2 + 1 / tau4).
double Effort(const Technique& technique, double tau2, double tau4);

}  // namespace salto::design
