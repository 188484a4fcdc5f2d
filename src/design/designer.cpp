#include "salto/design/designer.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <optional>
#include <set>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>
#include <utility>

#include "detail/name_table.hpp"
#include "salto/design/joint_ranges.hpp"
#include "salto/mass_properties.hpp"
#include "salto/theory/euler_top.hpp"
#include "salto/theory/kick.hpp"
#include "salto/theory/phase_split.hpp"

namespace salto::design {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2 * std::numbers::pi;

// y counts as a principal axis of the somersault shape when its products of inertia are below
// this fraction of the trace: the presets give ~1e-18; a product of 1e-12 would push L off the
// (unstable) steady somersault by far less than the designer's 1e-11 axis tolerance.
constexpr double kSteadyProductTolerance = 1e-12;

// The contract of a designed dive (docs/design.md): simulated with the default options it
// lands within this many radians of m somersaults and n twists, this close to the axis.
constexpr double kContractTolerance = 1e-6;

// The timing iterations stop once |(L_x, L_z)| / l is below this fraction of the axis
// tolerance: 1e-13 with the default, above the ~1e-14 noise of the shooting runs.
constexpr double kAxisStop = 1e-2;

// A pure-somersault time this close to 0 (s) is taken as 0, so that no stage of zero length
// (a breakpoint on top of another) appears in the dive.
constexpr double kZeroTime = 1e-12;

// Two times with 3 decimals, or as many more as it takes to tell them apart.
std::pair<std::string, std::string> DistinctTimes(double a, double b) {
  for (int digits = 3;; ++digits) {
    std::string x = fmt::format("{:.{}f}", a, digits), y = fmt::format("{:.{}f}", b, digits);
    if (x != y || digits == 12) return {x, y};
  }
}

std::string Deg(double rad) { return fmt::format("{:.2f} deg", rad * 180 / kPi); }

// A technique resolved on a body: the somersault and twisting shapes and both actions as moves
// of coordinate indices, each action's moves ordered by coordinate and start.
struct PlannedMove {
  int coordinate = 0;
  double at = 0, duration = 0, to = 0;
  Profile profile = Profile::kCosine;
};
struct Plan {
  // S0 (take-off, stage 1), S1 (stage 3) and the shape of stage 5 (S0 but with a contact
  // tilt, whose take-off shape may differ from the landing one), rad
  Eigen::VectorXd q0, q1, q_end;
  std::vector<PlannedMove> start, stop;
  std::vector<int> order;  // the coordinates the technique names, in the order it names them
  double start_duration = 0, stop_duration = 0;  // s
};

// A stop action must end in the somersault shape to this many radians (its angles are typed
// in degrees or copied from the start: any real mismatch is far larger).
constexpr double kShapeMatch = 1e-9;

// Resolves `t` on `body` into *plan; returns the reason when it does not fit (empty when it
// does). IsValid and the designer share it.
std::string PlanTechnique(const BodyModel& body, const Technique& t, Plan* plan) {
  const int nq = body.num_coordinates();
  Plan p;
  p.q0 = Eigen::VectorXd::Zero(nq);
  auto find = [&](const std::string& name, int* index) -> std::string {
    *index = body.FindCoordinate(name);
    if (*index >= 0) return "";
    std::string names;
    for (const Coordinate& k : body.coordinates()) names += (names.empty() ? "" : ", ") + k.name;
    return fmt::format("the body has no coordinate '{}' (it has: {})", name,
                       names.empty() ? "none" : names);
  };
  auto name_once = [&](int i) {
    if (std::find(p.order.begin(), p.order.end(), i) == p.order.end()) p.order.push_back(i);
  };
  if (t.changes.empty() && t.start.empty() && t.stop.empty())
    return "the technique names no coordinate";
  std::set<std::string> seen;
  for (const ShapeChange& c : t.changes) {
    int i = 0;
    if (std::string why = find(c.coordinate, &i); !why.empty()) return why;
    if (!seen.insert(c.coordinate).second)
      return fmt::format("coordinate '{}' is named twice", c.coordinate);
    if (!std::isfinite(c.from) || !std::isfinite(c.to))
      return fmt::format("coordinate '{}': the angles must be finite", c.coordinate);
    p.q0[i] = c.from;
    name_once(i);
    if (c.from != c.to) p.start.push_back({i, 0, t.move_time, c.to, t.profile});
  }
  if (!(std::isfinite(t.move_time) && t.move_time > 0 && t.move_time <= 10))
    return fmt::format("the move time must lie in (0, 10] s; found {}", t.move_time);
  // the moves of an action, checked, appended to *out
  auto add = [&](const std::vector<ActionMove>& moves, const char* action,
                 std::vector<PlannedMove>* out) -> std::string {
    for (const ActionMove& m : moves) {
      int i = 0;
      if (std::string why = find(m.coordinate, &i); !why.empty()) return why;
      if (!std::isfinite(m.to))
        return fmt::format("{} action, coordinate '{}': the angle must be finite", action,
                           m.coordinate);
      if (!(std::isfinite(m.at) && m.at >= 0 && m.at <= 10))
        return fmt::format("{} action, coordinate '{}': the start must lie in [0, 10] s; found {}",
                           action, m.coordinate, m.at);
      if (!(std::isfinite(m.duration) && m.duration > 0 && m.duration <= 10))
        return fmt::format(
            "{} action, coordinate '{}': the duration must lie in (0, 10] s; found {}", action,
            m.coordinate, m.duration);
      name_once(i);
      out->push_back({i, m.at, m.duration, m.to, m.profile});
    }
    return "";
  };
  // orders an action's moves, checks that no coordinate makes two at once, and returns the
  // shape it ends in from `from`
  auto settle = [&](std::vector<PlannedMove>* moves, const char* action,
                    const Eigen::VectorXd& from, Eigen::VectorXd* end,
                    double* duration) -> std::string {
    std::stable_sort(moves->begin(), moves->end(), [](const PlannedMove& x, const PlannedMove& y) {
      return x.coordinate != y.coordinate ? x.coordinate < y.coordinate : x.at < y.at;
    });
    *end = from;
    *duration = 0;
    for (size_t k = 0; k < moves->size(); ++k) {
      const PlannedMove& m = (*moves)[k];
      if (k > 0 && (*moves)[k - 1].coordinate == m.coordinate) {
        const PlannedMove& prev = (*moves)[k - 1];
        if (m.at < prev.at + prev.duration - 1e-12)
          return fmt::format(
              "{} action: two moves of '{}' at once ({} s to {} s and from {} s); one coordinate "
              "moves one move at a time",
              action, body.coordinate(m.coordinate).name, prev.at, prev.at + prev.duration, m.at);
      }
      (*end)[m.coordinate] = m.to;
      *duration = std::max(*duration, m.at + m.duration);
    }
    return "";
  };
  if (std::string why = add(t.start, "start", &p.start); !why.empty()) return why;
  if (std::string why = settle(&p.start, "start", p.q0, &p.q1, &p.start_duration); !why.empty())
    return why;
  if (!(std::isfinite(t.contact_tilt) && std::abs(t.contact_tilt) < kPi / 2))
    return fmt::format("the contact tilt must lie in (-90, 90) deg; found {}", Deg(t.contact_tilt));
  if (p.start.empty() && t.contact_tilt == 0)
    return "no coordinate changes (every 'from' equals its 'to'): nothing starts a twist";
  if (t.stop.empty()) {
    // the start mirrored in time: each move reversed (the profiles are symmetric,
    // f(1 - s) = 1 - f(s)), the last one first, back to the angle it started from
    p.stop_duration = p.start_duration;
    for (size_t k = 0; k < p.start.size(); ++k) {
      const PlannedMove& m = p.start[k];
      const bool first = k == 0 || p.start[k - 1].coordinate != m.coordinate;
      const double before = first ? p.q0[m.coordinate] : p.start[k - 1].to;
      p.stop.push_back(
          {m.coordinate, p.start_duration - m.at - m.duration, m.duration, before, m.profile});
    }
    Eigen::VectorXd end;
    double length = 0;
    if (std::string why = settle(&p.stop, "stop", p.q1, &end, &length); !why.empty()) return why;
    p.q_end = p.q0;
  } else {
    if (std::string why = add(t.stop, "stop", &p.stop); !why.empty()) return why;
    Eigen::VectorXd& end = p.q_end;
    if (std::string why = settle(&p.stop, "stop", p.q1, &end, &p.stop_duration); !why.empty())
      return why;
    for (int i = 0; i < nq && t.contact_tilt == 0; ++i)
      if (std::abs(end[i] - p.q0[i]) > kShapeMatch)
        return fmt::format(
            "the stop action leaves '{}' at {}, not in the somersault shape ({}): without a "
            "contact tilt it must end where the somersault started",
            body.coordinate(i).name, Deg(end[i]), Deg(p.q0[i]));
  }
  if (p.stop.empty())
    return "a contact twist without a start action needs a stop action (Technique::stop) to "
           "end the twist";
  if (plan) *plan = std::move(p);
  return "";
}

Plan PlanOf(const BodyModel& body, const Technique& t) {
  Plan p;
  const std::string why = PlanTechnique(body, t, &p);
  if (!why.empty()) throw DesignError(DesignError::Kind::kBadRequest, why);
  return p;
}

// Motion of the technique with these timings: the start action at tau1 scaled to tau2 and,
// with `with_return`, the stop action at tau1 + tau2 + tau3 scaled to tau4. An action of length
// 0 is left out (tau2 = tau4 = 0: every coordinate holds S0). A move starts at
// begin + (at / D) tau and lasts (duration / D) tau, so that the one move of the paper's
// technique (at 0, duration D) is exactly [tau1, tau1 + tau2].
Motion MotionOf(const BodyModel& body, const Plan& p, const Timings& tm, bool with_return) {
  std::vector<CoordinateMotionSpec> specs;
  for (int i : p.order) {
    CoordinateMotionSpec s;
    s.coordinate = body.coordinate(i).name;
    s.start = p.q0[i];
    auto put = [&](const std::vector<PlannedMove>& moves, double begin, double D, double tau) {
      if (!(tau > 0 && D > 0)) return;
      for (const PlannedMove& m : moves)
        if (m.coordinate == i)
          s.moves.push_back({begin + (m.at / D) * tau, (m.duration / D) * tau, m.to, m.profile});
    };
    put(p.start, tm.tau1, p.start_duration, tm.tau2);
    if (with_return) put(p.stop, tm.tau1 + tm.tau2 + tm.tau3, p.stop_duration, tm.tau4);
    specs.push_back(std::move(s));
  }
  return Motion::Build(body, specs);
}

void CheckTechnique(const BodyModel& body, const Technique& t) {
  std::string why;
  if (!t.IsValid(body, &why)) throw DesignError(DesignError::Kind::kBadRequest, why);
}

// I_yy of the somersault shape, after checking that L = (0, l, 0) is a steady rotation there.
double SomersaultInertia(const BodyModel& body, const Technique& t) {
  const Eigen::Matrix3d I = InertiaAtShape(body, PlanOf(body, t).q_end);
  const double scale = I.trace();
  if (std::abs(I(0, 1)) > kSteadyProductTolerance * scale ||
      std::abs(I(1, 2)) > kSteadyProductTolerance * scale)
    throw DesignError(
        DesignError::Kind::kNotSteady,
        fmt::format("in the somersault shape y is not a principal axis (I_xy = {:.3g}, "
                    "I_yz = {:.3g} kg m^2), so L_B = (0, l, 0) is no steady "
                    "somersault; make the somersault shape symmetric left-right",
                    I(0, 1), I(1, 2)));
  return I(1, 1);
}

// L_B(0) along body y: (0, l, 0) forward, (0, -l, 0) backward (l > 0), turned towards +z by
// the contact tilt c: (0, +-l cos c, l sin c); exactly (0, +-l, 0) for c = 0.
Eigen::Vector3d TakeoffMomentum(double l, SomersaultDirection direction, double tilt = 0) {
  const double y = direction == SomersaultDirection::kBackward ? -l : l;
  return tilt == 0 ? Eigen::Vector3d(0, y, 0)
                   : Eigen::Vector3d(0, y * std::cos(tilt), l * std::sin(tilt));
}

// The twist a simulation did: its final twist angle less its initial one. The initial angle is
// 0 forward and pi backward (the frame W' has x' = -x_W when l_W points along -y_W).
double TwistDone(const SimulationResult& r) {
  return r.angles.twist - (r.intervals.empty() ? 0.0 : r.intervals.front().angles_start.twist);
}

// The rigid Euler top of the twisting shape through L_B (body frame).
theory::EulerTopOrbit TwistOrbit(const Eigen::Matrix3d& I_t, const Eigen::Vector3d& L_B) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I_t);
  return theory::SolveEulerTop(eig.eigenvalues(), eig.eigenvectors().transpose() * L_B);
}

// The core dive (tau1 = tau5 = 0) and what the shooting needs from its end.
struct CoreRun {
  Eigen::Vector2d r = Eigen::Vector2d::Zero();  // (L_x, L_z) / l after stage 4
  double somersault = 0, twist = 0;
};

class CoreShooter {
 public:
  CoreShooter(const BodyModel& body, const Technique& t, double l, const DesignOptions& o,
              SomersaultDirection direction)
      : body_(body), t_(t), l_(l), o_(o), direction_(direction) {}

  CoreRun Run(double tau3, double tau4) {
    Timings tm;
    tm.tau2 = t_.StartDuration();
    tm.tau3 = tau3;
    tm.tau4 = tau4;
    const SimulationResult r =
        Simulate(BuildDive(body_, t_, l_, tm, "core", direction_), o_.shooting);
    ++simulations_;
    CoreRun c;
    c.r = Eigen::Vector2d(r.L_B.x(), r.L_B.z()) / l_;
    c.somersault = r.angles.somersault;
    c.twist = TwistDone(r);
    return c;
  }
  int simulations() const { return simulations_; }

 private:
  const BodyModel& body_;
  const Technique& t_;
  double l_;
  const DesignOptions& o_;
  SomersaultDirection direction_;
  int simulations_ = 0;
};

// Stage 2 alone at momentum l: where the move leaves L_B (body frame), the stage-3 orbit
// through it, and the twist the move does (rad). Throws kNoTwist when the orbit does not twist.
struct MoveEnd {
  Eigen::Vector3d L_B;
  theory::EulerTopOrbit orbit;
  double twist = 0;
};

MoveEnd SimulateMove(const BodyModel& body, const Technique& technique, double l,
                     const DesignOptions& options, SomersaultDirection direction) {
  const Plan plan = PlanOf(body, technique);
  const Eigen::Vector3d L0 = TakeoffMomentum(l, direction, technique.contact_tilt);
  MoveEnd end{L0, {}, 0};
  if (plan.start_duration > 0) {  // a contact twist alone has no stage 2
    Timings stage2;
    stage2.tau2 = plan.start_duration;
    const Dive d{"stage 2", body, MotionOf(body, plan, stage2, false), L0, plan.start_duration, {}};
    const SimulationResult r = Simulate(d, options.shooting);
    end.L_B = r.L_B;
    end.twist = TwistDone(r);
  }
  end.orbit = TwistOrbit(InertiaAtShape(body, plan.q1), end.L_B);
  if (end.orbit.family != theory::EulerTopOrbit::Family::kAroundSmallest || end.orbit.steady)
    throw DesignError(
        DesignError::Kind::kNoTwist,
        fmt::format("at l = {:.4g} kg m^2/s the move leaves L_B {} off the somersault axis on "
                    "an orbit that does not twist",
                    l,
                    Deg(std::acos(std::clamp(TakeoffMomentum(1, direction).y() * end.L_B.y() / l,
                                             -1.0, 1.0)))));
  return end;
}

// How near the move back brings L_B to the somersault axis when stage 3 stops close to an odd
// number of half twists, where the axis is reached with L_B along -y (forward) or +y
// (backward): the least angle between them over tau3 in one twist period round the guess,
// from a grid refined by golden-section search. The refusal of odd half twists reports it.
struct HalfTwistMiss {
  double tau3 = 0;         // s
  double angle = 0;        // rad
  double move_twists = 0;  // turns, the twist of one move
};

HalfTwistMiss NearestReturnAtHalfTwists(const BodyModel& body, const Technique& technique,
                                        int half_twists, double l, const DesignOptions& options,
                                        SomersaultDirection direction) {
  const MoveEnd move = SimulateMove(body, technique, l, options, direction);
  const double T_t = move.orbit.period;
  const double guess = (half_twists / 2.0 - 2 * std::abs(move.twist) / kTwoPi) * T_t;
  const double lo = std::max(0.0, guess - T_t / 2), hi = guess + T_t / 2;
  const Eigen::Vector3d axis = -TakeoffMomentum(1, direction);  // where L_B would have to end
  auto miss = [&](double tau3) {
    Timings tm;
    tm.tau2 = technique.StartDuration();
    tm.tau3 = tau3;
    tm.tau4 = technique.StopDuration();
    const SimulationResult r =
        Simulate(BuildDive(body, technique, l, tm, "half twists", direction), options.shooting);
    return std::acos(std::clamp(r.L_B.normalized().dot(axis), -1.0, 1.0));
  };
  constexpr int kGrid = 24;
  double best = lo, best_angle = INFINITY;
  for (int i = 0; i <= kGrid; ++i) {
    const double tau3 = lo + (hi - lo) * i / kGrid, angle = miss(tau3);
    if (angle < best_angle) best = tau3, best_angle = angle;
  }
  // Brent's minimisation in the grid cells either side of the best point, to 2^-24 relative
  // (a few microseconds of tau3: the reported angle is shown to 0.01 deg)
  const double cell = (hi - lo) / kGrid;
  std::uintmax_t iterations = 40;
  const auto [tau3, angle] = boost::math::tools::brent_find_minima(
      miss, std::max(lo, best - cell), std::min(hi, best + cell), 24, iterations);
  const double move_twists = std::abs(move.twist) / kTwoPi;
  return angle < best_angle ? HalfTwistMiss{tau3, angle, move_twists}
                            : HalfTwistMiss{best, best_angle, move_twists};
}

// Result of SolveIncreasing: a root, or the edge of f's domain when f < 0 up to it.
struct Root {
  bool found = false;     // |f(x)| <= ftol
  bool boundary = false;  // f(x) < 0 and f is undefined just above x (within 1e-7 x)
  double x = NAN;
};

// Finds x > 0 with |f(x)| <= ftol for an increasing f, from a guess x0. f returns nullopt
// where it is undefined on the high side (treated as positive). A bracket is found by geometric
// steps from x0 (hand-written: Boost's bracket_and_solve_root cannot step over an undefined
// region), then Boost.Math's TOMS 748 solves inside it; it shrinks the bracket to the edge of
// the domain (1e-7 x) when f < 0 up to it.
Root SolveIncreasing(const std::function<std::optional<double>(double)>& f, double x0, double ftol,
                     int max_iterations) {
  constexpr double kGrow = 1.3;
  double lo = NAN, hi = NAN, f_lo = NAN, f_hi = NAN;  // f_hi NaN: undefined there
  const auto done = [](double x) { return Root{true, false, x}; };
  std::optional<double> v = f(x0);
  if (v && std::abs(*v) <= ftol) return done(x0);
  // each x is one end of the bracket; from x0, step up while f < 0, down otherwise
  const auto take = [&](double x) {
    if (v && *v < 0)
      lo = x, f_lo = *v;
    else
      hi = x, f_hi = v ? *v : NAN;
  };
  const bool up = v && *v < 0;
  take(x0);
  double x = x0;
  for (int k = 0; k < 60 && (std::isnan(lo) || std::isnan(hi)); ++k) {
    x = up ? x * kGrow : x / kGrow;
    v = f(x);
    if (v && std::abs(*v) <= ftol) return done(x);
    take(x);
  }
  if (std::isnan(lo) || std::isnan(hi)) return {};
  // TOMS 748 sees 0 where |f| <= ftol (it stops there) and, where f is undefined, a positive
  // value larger than any it has seen, so that its interpolation steps towards the defined side
  double root = NAN, largest = std::max({1.0, std::abs(f_lo), std::isnan(f_hi) ? 0 : f_hi});
  std::set<double> undefined;
  if (std::isnan(f_hi)) undefined.insert(hi);
  auto g = [&](double x) {
    if (!std::isnan(root)) return 0.0;
    const std::optional<double> y = f(x);
    if (!y) {
      undefined.insert(x);
      return 2 * largest;
    }
    largest = std::max(largest, std::abs(*y));
    if (std::abs(*y) <= ftol) {
      root = x;
      return 0.0;
    }
    return *y;
  };
  auto tolerance = [&](double a, double b) {
    return b - a <= (undefined.count(b) ? 1e-7 : 1e-15) * b;
  };
  std::uintmax_t iterations = 4 * max_iterations;
  const auto [a, b] = boost::math::tools::toms748_solve(
      g, lo, hi, f_lo, std::isnan(f_hi) ? 2 * largest : f_hi, tolerance, iterations);
  if (!std::isnan(root)) return done(root);
  if (undefined.count(b) && b - a <= 1e-7 * b) return Root{false, true, a};
  return {};
}

// The momentum l that makes `target` with the pure somersault filling the rest of the flight
// (tau1 + tau5 may come out negative: the caller checks), and its core.
struct MomentumSolution {
  double l = 0;
  TwistCore core;
  double pure_somersault = 0;  // tau1 + tau5, s
  int simulations = 0;
};

std::optional<MomentumSolution> SolveMomentum(const BodyModel& body, const Technique& t,
                                              const Target& target, double I_yy, double l0,
                                              const DesignOptions& o) {
  MomentumSolution best;
  int sims = 0;
  auto F = [&](double l) -> std::optional<double> {
    try {
      TwistCore core =
          SolveTwistCoreHalfTwists(body, t, target.half_twists(), l, o, target.direction);
      sims += core.simulations;
      const double pure = target.flight_time - core.tau3 - core.tau2 - core.tau4;
      const double value = core.somersault + l * pure / I_yy - kTwoPi * target.somersaults;
      best = {l, core, pure, 0};
      return value;
    } catch (const DesignError& e) {
      // too large an l: n twists do not fit, or (asymmetric body) no tau4 returns L_B
      if (e.kind() == DesignError::Kind::kNoTwist || e.kind() == DesignError::Kind::kNoConvergence)
        return std::nullopt;
      throw;
    }
  };
  const Root root = SolveIncreasing(F, l0, o.somersault_tolerance, o.max_iterations);
  if (!root.found) return std::nullopt;  // no root: at the edge the flight is too short
  if (best.l != root.x) F(root.x);
  best.simulations = sims;
  return best;
}

}  // namespace

namespace {

constexpr ReturnTimingInfo kReturnTimings[] = {
    {ReturnTiming::kAuto, "auto", "mirror where it reaches the somersault axis, else adjust"},
    {ReturnTiming::kMirror, "mirror", "the move back is the first move reversed (tau4 = tau2)"},
    {ReturnTiming::kAdjust, "adjust", "tau4 is solved for with tau3"},
};

}  // namespace

std::span<const ReturnTimingInfo> ReturnTimings() { return kReturnTimings; }

const char* ReturnTimingName(ReturnTiming timing) {
  return detail::NameIn(ReturnTimings(), &ReturnTimingInfo::timing, timing);
}

std::optional<ReturnTiming> ReturnTimingNamed(std::string_view name) {
  return detail::ValueNamed(ReturnTimings(), &ReturnTimingInfo::timing, name);
}

bool Technique::IsValid(const BodyModel& body, std::string* error) const {
  const std::string why = PlanTechnique(body, *this, nullptr);
  if (!why.empty() && error) *error = why;
  return why.empty();
}

namespace {
// The end of the last move of an action: `changes` that move last move_time from 0.
double ActionLength(const std::vector<ActionMove>& moves, double from_changes) {
  double end = from_changes;
  for (const ActionMove& m : moves) end = std::max(end, m.at + m.duration);
  return end;
}
}  // namespace

double Technique::StartDuration() const {
  const bool any = std::any_of(changes.begin(), changes.end(),
                               [](const ShapeChange& c) { return c.from != c.to; });
  return ActionLength(start, any ? move_time : 0);
}

double Technique::StopDuration() const {
  return stop.empty() ? StartDuration() : ActionLength(stop, 0);
}

Technique OneArmTechnique(double move_time) {
  return {{{"right_arm_abduction", kPi, 0}}, move_time, Profile::kCosine};
}

Technique HumanTechnique(double move_time) {
  return {{{"right_shoulder_abduction", kPi, 0}, {"left_shoulder_abduction", kPi, kPi}},
          move_time,
          Profile::kCosine};
}

Technique HumanTechniqueIn(BodyPosition position, double move_time) {
  Technique t = HumanTechnique(move_time);
  if (position == BodyPosition::kStraight) return t;
  const double hips = position == BodyPosition::kPike ? kPikeHipFlexion : kTuckHipFlexion;
  for (const char* side : {"left_", "right_"}) {
    t.changes.push_back({std::string(side) + "hip_flexion", hips, 0});
    if (position == BodyPosition::kTuck)
      t.changes.push_back({std::string(side) + "knee_flexion", kTuckKneeFlexion, 0});
  }
  return t;
}

bool DesignOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (!(split >= 0 && split <= 1)) return fail("split must lie in [0, 1]");
  if (!shooting.IsValid(error)) return false;
  if (shooting.samples != 0) return fail("the shooting runs take no samples");
  if (!(axis_tolerance > 0 && axis_tolerance <= 1e-7))
    return fail("axis_tolerance must lie in (0, 1e-7] rad");
  if (!(somersault_tolerance > 0 && somersault_tolerance <= 1e-7))
    return fail("somersault_tolerance must lie in (0, 1e-7] rad");
  if (max_iterations < 5 || max_iterations > 1000)
    return fail("max_iterations must lie in [5, 1000]");
  return true;
}

Technique ComposeTechnique(const BodyModel& body, const Technique& base,
                           const std::vector<ShapeChange>& moves, const Motion* held_from,
                           double move_time, Profile profile) {
  Technique t = moves.empty() ? base : Technique{};
  if (held_from) {
    std::vector<double> q(body.num_coordinates()), qdot(body.num_coordinates());
    held_from->Evaluate(0, q.data(), qdot.data());
    for (int i = 0; i < body.num_coordinates(); ++i) {
      const std::string& name = body.coordinate(i).name;
      const bool named = std::any_of(moves.begin(), moves.end(),
                                     [&](const ShapeChange& m) { return m.coordinate == name; });
      if (!named && q[i] != 0) t.changes.push_back({name, q[i], q[i]});
    }
  }
  t.changes.insert(t.changes.begin(), moves.begin(), moves.end());
  t.move_time = move_time;
  t.profile = profile;
  return t;
}

std::string Describe(const DesignError& error) {
  switch (error.kind()) {
    case DesignError::Kind::kBadRequest:
      return error.what();
    case DesignError::Kind::kNoConvergence:
      return std::string("the design did not converge: ") + error.what();
    default:
      return std::string("no such dive: ") + error.what();
  }
}

double TwistCore::PureSomersaultTime(double somersaults, double somersault_inertia) const {
  return (kTwoPi * somersaults - somersault) * somersault_inertia / l;
}

Dive BuildDive(const BodyModel& body, const Technique& technique, double l, const Timings& timings,
               const std::string& name, SomersaultDirection direction) {
  Dive d{name,
         body,
         MotionOf(body, PlanOf(body, technique), timings, true),
         TakeoffMomentum(l, direction, technique.contact_tilt),
         0,
         {}};
  d.duration = timings.flight_time();  // the same sum, in the same order, as the moves' ends
  return d;
}

KickEstimate EstimateKick(const BodyModel& body, const Technique& technique) {
  const Plan s = PlanOf(body, technique);
  KickEstimate k;
  k.somersault_inertia = SomersaultInertia(body, technique);
  k.e_s = 0.5 / k.somersault_inertia;
  // An instantaneous move: Omega ~ -I^-1 A dominates, so L_B turns by the kick's rotation
  // along the straight path from S0 to S1 (any profile: the kick does not depend on the timing)
  const Eigen::Matrix3d R = theory::KickRotation(body, theory::ShapePath::Straight(s.q0, s.q1));
  Eigen::Vector3d L = R * TakeoffMomentum(1, SomersaultDirection::kForward, technique.contact_tilt);
  L.normalize();
  k.tilt = std::acos(std::clamp(L.y(), -1.0, 1.0));
  const Eigen::Matrix3d I_t = InertiaAtShape(body, s.q1);
  k.twisting_shape_inertia = I_t(1, 1);
  k.e_t = 0.5 * L.dot(I_t.ldlt().solve(L));
  const theory::EulerTopOrbit orbit = TwistOrbit(I_t, L);
  k.twisting = orbit.family == theory::EulerTopOrbit::Family::kAroundSmallest && !orbit.steady;
  k.period = orbit.period;
  k.solid_angle = orbit.solid_angle;
  k.rotation = orbit.rotation;
  return k;
}

namespace {

// The residual of the twisting core for MINPACK (Eigen's port): (L_x, L_z) / l after stage 4
// as a function of x = (tau3) with tau4 fixed, or x = (tau3, tau4). Outside the timings a dive
// can have it extends the residual so that the solvers step back: linearly below tau3 = 0 (a
// root there means the twists do not fit), growing outside tau4 in [0.1, 4] times the stop
// action's own length. It asks the solver to stop (returns -1) at the first point within the
// stopping tolerance, which it keeps.
struct CoreResidual {
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };

  struct State {
    CoreShooter* shoot;
    double tau4_fixed, tau4_nominal, stop, h;
    std::optional<CoreRun> at_zero{}, near_zero{};  // r at tau3 = 0 and h, for extending,
    double extended_tau4 = NAN;                     // at this tau4
    bool done = false;
    double tau3 = 0, tau4 = 0;  // the point that met the stop
    CoreRun run{};
  };
  State* state;
  int n;

  int inputs() const { return n; }
  int values() const { return 2; }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    State& s = *state;
    const double tau3 = x[0], tau4_asked = n == 2 ? x[1] : s.tau4_fixed;
    const double tau4 = std::clamp(tau4_asked, 0.1 * s.tau4_nominal, 4 * s.tau4_nominal);
    const double excess = std::abs(tau4_asked - tau4) / s.tau4_nominal;
    Eigen::Vector2d r;
    if (tau3 >= 0) {
      const CoreRun run = s.shoot->Run(tau3, tau4);
      r = run.r;
      if (excess == 0 && r.norm() <= s.stop) {
        s.done = true, s.tau3 = tau3, s.tau4 = tau4, s.run = run;
        f.resize(2);
        f << r[0], r[1];
        return -1;
      }
    } else {
      if (!s.at_zero || s.extended_tau4 != tau4) {
        s.at_zero = s.shoot->Run(0, tau4);
        s.near_zero = s.shoot->Run(s.h, tau4);
        s.extended_tau4 = tau4;
      }
      r = s.at_zero->r + tau3 * (s.near_zero->r - s.at_zero->r) / s.h;
    }
    const double grow = 1 + 10 * excess;
    f.resize(2);
    f << grow * r[0], grow * r[1];
    return 0;
  }
};

}  // namespace

TwistCore SolveTwistCore(const BodyModel& body, const Technique& technique, int twists, double l,
                         const DesignOptions& options, SomersaultDirection direction) {
  if (twists < 1)
    throw DesignError(DesignError::Kind::kBadRequest, "the twisting core needs at least 1 twist");
  return SolveTwistCoreHalfTwists(body, technique, 2 * twists, l, options, direction);
}

TwistCore SolveTwistCoreHalfTwists(const BodyModel& body, const Technique& technique,
                                   int half_twists, double l, const DesignOptions& options,
                                   SomersaultDirection direction) {
  using Kind = DesignError::Kind;
  CheckTechnique(body, technique);
  std::string why;
  if (!options.IsValid(&why)) throw DesignError(Kind::kBadRequest, why);
  if (half_twists < 1)
    throw DesignError(Kind::kBadRequest, "the twisting core needs at least half a twist");
  if (!(std::isfinite(l) && l > 0))
    throw DesignError(Kind::kBadRequest, fmt::format("l must be positive; found {}", l));
  const double tau = technique.StopDuration();
  TwistCore core;
  core.l = l;
  core.half_twists = half_twists;
  core.twists = half_twists / 2;
  core.tau2 = technique.StartDuration();
  const double turns = half_twists / 2.0;  // the twists asked for, in turns
  const std::string asked =
      half_twists % 2 == 0 ? fmt::format("{} twist{}", core.twists, core.twists == 1 ? "" : "s")
                           : fmt::format("{} twists", turns);

  // stage 2 alone: where the move leaves L_B, and how much it twists
  {
    const MoveEnd move = SimulateMove(body, technique, l, options, direction);
    ++core.simulations;
    core.L_after_move = move.L_B;
    core.twist_period = move.orbit.period;
    core.solid_angle = move.orbit.solid_angle;
    core.twist = move.twist;  // stage-2 twist for the guess below
  }
  const double T_t = core.twist_period;
  const double move_twists = std::abs(core.twist) / kTwoPi;
  // twist count: the move, whole periods of stage 3, and the move back (about the same again)
  double tau3 = (turns - 2 * move_twists) * T_t;
  double tau4 = tau;
  const auto do_not_fit = [&] {
    return DesignError(Kind::kNoTwist,
                       fmt::format("{} do not fit at l = {:.4g} kg m^2/s: each move "
                                   "already twists {:.3f} turns",
                                   asked, l, move_twists));
  };
  if (tau3 < -T_t / 4) throw do_not_fit();
  tau3 = std::max(tau3, 0.0);  // the guess errs by a few ms: let the solve decide near 0

  CoreShooter shoot(body, technique, l, options, direction);
  const double h = 1e-6 * T_t;
  // MINPACK's forward differences step sqrt(epsfcn) |x|: 1e-6 of the timing, as h above
  constexpr double kEpsfcn = 1e-12;
  CoreResidual::State state{&shoot, tau, tau, kAxisStop * options.axis_tolerance, h};
  // The mirror return (tau4 = the stop action's own length): Levenberg-Marquardt (MINPACK
  // lmdif) on the two components of r(tau3). On a body without the front-back symmetry the
  // residual has a non-zero minimum, where it stops on the relative reduction (ftol).
  CoreRun run;
  {
    CoreResidual f{&state, 1};
    Eigen::NumericalDiff<CoreResidual> diff(f, kEpsfcn);
    Eigen::LevenbergMarquardt<Eigen::NumericalDiff<CoreResidual>> lm(diff);
    lm.parameters.ftol = 1e-6;
    lm.parameters.xtol = 1e-12;
    lm.parameters.maxfev = 4 * options.max_iterations;
    // the first step bound a tenth of |x| (MINPACK's default is 100 |x|): a larger first step
    // can leave for a minimum a whole twist away
    lm.parameters.factor = 0.1;
    Eigen::VectorXd x(1);
    x << tau3;
    lm.minimize(x);
    if (state.done) {
      tau3 = state.tau3;
      run = state.run;
    } else {
      tau3 = x[0];
      run = tau3 >= 0 ? shoot.Run(tau3, tau4) : CoreRun{};
      if (tau3 < 0) run.r = Eigen::Vector2d::Constant(INFINITY);
    }
  }
  const bool mirror_ok = run.r.norm() <= options.axis_tolerance;
  if (!mirror_ok && tau3 <= 1e-6 * T_t) throw do_not_fit();  // it wants tau3 < 0
  if (!mirror_ok && options.return_timing == ReturnTiming::kMirror)
    throw DesignError(Kind::kAsymmetric,
                      fmt::format("with the mirror-image return (tau4 = tau2 = {} s) L_B ends at "
                                  "best {:.3g} rad off the somersault axis at l = {:.4g} kg "
                                  "m^2/s (tau3 = {:.6f} s): the body lacks the front-back "
                                  "symmetry that makes one timing enough; let tau4 adjust",
                                  tau, run.r.norm(), l, tau3));
  if (!mirror_ok || options.return_timing == ReturnTiming::kAdjust) {
    // (tau3, tau4): Powell's hybrid method (MINPACK hybrd) with forward-difference Jacobians
    // and Broyden's updates. The Jacobian is ill-conditioned (both timings move L_B after
    // stage 4 in nearly the same direction), which the dogleg's trust region handles.
    state.done = false;
    CoreResidual f{&state, 2};
    Eigen::HybridNonLinearSolver<CoreResidual> solver(f);
    solver.parameters.epsfcn = kEpsfcn;
    solver.parameters.xtol = 1e-14;
    solver.parameters.maxfev = 10 * options.max_iterations;
    // the first trust region a tenth of |x|, as for the mirror solve
    solver.parameters.factor = 0.1;
    Eigen::VectorXd x(2);
    x << tau3, tau4;
    solver.solveNumericalDiff(x);
    if (state.done) {
      tau3 = state.tau3;
      tau4 = state.tau4;
      run = state.run;
    } else {
      tau3 = std::max(x[0], 0.0);
      tau4 = std::clamp(x[1], 0.1 * tau, 4 * tau);
      run = shoot.Run(tau3, tau4);
    }
    core.return_adjusted = true;
  }
  core.tau3 = tau3;
  core.tau4 = tau4;
  core.somersault = run.somersault;
  core.twist = run.twist;
  core.off_axis = run.r.norm();
  core.simulations += shoot.simulations();
  if (!(core.off_axis <= options.axis_tolerance) && tau3 <= 1e-6 * T_t) throw do_not_fit();
  if (tau3 < 0 || !(core.off_axis <= options.axis_tolerance))
    throw DesignError(Kind::kNoConvergence,
                      fmt::format("at l = {:.4g} kg m^2/s the timing for {} did not "
                                  "converge: L_B ends {:.3g} rad off the somersault axis "
                                  "(tau3 = {:.6f} s, tau4 = {:.6f} s)",
                                  l, asked, core.off_axis, tau3, tau4));
  const long done = std::lround(std::abs(core.twist) / kPi);
  if (done != half_twists)
    throw DesignError(Kind::kNoConvergence,
                      fmt::format("at l = {:.4g} kg m^2/s the timing converged to {} twists "
                                  "instead of {} (tau3 = {:.6f} s)",
                                  l, done / 2.0, turns, tau3));
  return core;
}

std::string MinimumFlight::Where() const {
  switch (limit) {
    case Limit::kTwistsStopFitting:
      return fmt::format("at l = {:.2f} kg m^2/s, where {} twist{} stop{} fitting: tau3 = 0", l,
                         core.twists, core.twists == 1 ? "" : "s", core.twists == 1 ? "s" : "");
    case Limit::kSolverLimit:
      return fmt::format("at l = {:.2f} kg m^2/s, above which the timing solve does not converge",
                         l);
    case Limit::kPureTwisting:
      break;
  }
  return fmt::format("the pure twisting somersault at l = {:.2f} kg m^2/s, tau1 = tau5 = 0", l);
}

namespace {

// FindMinimumFlight for a number of half twists.
MinimumFlight MinimumFlightHalfTwists(const BodyModel& body, const Technique& technique,
                                      double somersaults, int half_twists,
                                      const DesignOptions& options, SomersaultDirection direction) {
  using Kind = DesignError::Kind;
  const KickEstimate kick = EstimateKick(body, technique);
  if (half_twists < 1)
    throw DesignError(Kind::kBadRequest, "the minimum flight needs at least half a twist");
  const double twists = half_twists / 2.0;
  if (!kick.twisting)
    throw DesignError(Kind::kNoTwist,
                      fmt::format("the move tilts L_B by {} in the kick model, onto an orbit that "
                                  "does not twist",
                                  Deg(kick.tilt)));
  const double least = twists * kick.rotation / kTwoPi;
  if (least >= somersaults)
    throw DesignError(
        Kind::kUnreachable,
        fmt::format("with {} twist{} this body makes at least {:.3f} somersaults ({:.3f} per "
                    "twist while twisting, the kick-model limit of small l); {} is not reachable",
                    twists, twists == 1 ? "" : "s", least, kick.rotation / kTwoPi, somersaults));
  MinimumFlight best;
  double first_failure = INFINITY;  // smallest l where the core failed, and why
  Kind failure = Kind::kNoTwist;
  auto G = [&](double l) -> std::optional<double> {
    try {
      best.core = SolveTwistCoreHalfTwists(body, technique, half_twists, l, options, direction);
      best.l = l;
      return best.core.somersault - kTwoPi * somersaults;
    } catch (const DesignError& e) {
      if (e.kind() != Kind::kNoTwist && e.kind() != Kind::kNoConvergence) throw;
      if (l < first_failure) first_failure = l, failure = e.kind();
      return std::nullopt;
    }
  };
  // guess: the kick model's rotation rate plus the moves' somersault (about 2 tau l / I_yy)
  const double l0 =
      std::max(1e-3, (kTwoPi * somersaults - twists * kick.rotation) * kick.somersault_inertia /
                         (technique.StartDuration() + technique.StopDuration()));
  const Root root = SolveIncreasing(G, l0, options.somersault_tolerance, options.max_iterations);
  if (!root.found && !root.boundary)
    throw DesignError(Kind::kNoConvergence,
                      fmt::format("no momentum found for the shortest flight with {} twists and "
                                  "{} somersaults",
                                  twists, somersaults));
  if (best.l != root.x) G(root.x);
  // At a boundary the n twists stop fitting (tau3 -> 0) before the core reaches m somersaults:
  // the shortest flight there still has some pure somersault.
  const double pure =
      root.found
          ? 0
          : std::max(0.0, best.core.PureSomersaultTime(somersaults, kick.somersault_inertia));
  best.flight_time = best.core.tau2 + best.core.tau3 + best.core.tau4 + pure;
  best.limit = root.found                        ? MinimumFlight::Limit::kPureTwisting
               : failure == Kind::kNoConvergence ? MinimumFlight::Limit::kSolverLimit
                                                 : MinimumFlight::Limit::kTwistsStopFitting;
  return best;
}

}  // namespace

MinimumFlight FindMinimumFlight(const BodyModel& body, const Technique& technique,
                                double somersaults, int twists, const DesignOptions& options,
                                SomersaultDirection direction) {
  if (twists < 1)
    throw DesignError(DesignError::Kind::kBadRequest, "the minimum flight needs at least 1 twist");
  return MinimumFlightHalfTwists(body, technique, somersaults, 2 * twists, options, direction);
}

MinimumFlight FindMinimumFlightHalfTwists(const BodyModel& body, const Technique& technique,
                                          double somersaults, int half_twists,
                                          const DesignOptions& options,
                                          SomersaultDirection direction) {
  return MinimumFlightHalfTwists(body, technique, somersaults, half_twists, options, direction);
}

namespace {

// Throws kUnreachable for a target with an odd number of half twists, with the angle by which
// the move back (the mirror, or the technique's own stop action at its own length) misses the
// axis at the l the kick model gives for the target.
[[noreturn]] void RefuseHalfTwists(const BodyModel& body, const Technique& technique,
                                   const Target& target, double I_yy,
                                   const DesignOptions& options) {
  const int half = target.half_twists();
  const KickEstimate k = EstimateKick(body, technique);
  if (!k.twisting)
    throw DesignError(DesignError::Kind::kNoTwist,
                      fmt::format("the move tilts L_B by {} in the kick model, onto an orbit that "
                                  "does not twist",
                                  Deg(k.tilt)));
  // the kick model's corollary with n = half / 2 twists, as DesignDive guesses l
  const double n = half / 2.0, T = target.flight_time;
  double l =
      I_yy *
      (kTwoPi * target.somersaults + n * k.solid_angle - 2 * n * k.period * (k.e_t - k.e_s)) / T;
  if (!(l > 0)) l = kTwoPi * target.somersaults * I_yy / T;
  const HalfTwistMiss miss =
      NearestReturnAtHalfTwists(body, technique, half, l, options, target.direction);
  // at tau3 = 0 the two moves alone twist more than the target: say so
  const std::string at_zero =
      miss.tau3 <= 1e-9 ? fmt::format(", the shortest stage 3: each move alone twists {:.3f} turns",
                                      miss.move_twists)
                        : "";
  if (technique.HasOwnStop())
    throw DesignError(
        DesignError::Kind::kUnreachable,
        fmt::format("{} half twist{} ({} twists) do not end on the somersault axis with this "
                    "technique's own stop action: no stage-3 and stop-action timing (tau3, tau4) "
                    "brings L_B back. At l = {:.2f} kg m^2/s, with the stop action at its own "
                    "length, L_B ends at best {} from the axis (tau3 = {:.3f} s{}); the start "
                    "action tilts it by {} (kick model). A stop action ending in a left-right "
                    "symmetric shape turns L_B back by about the start's rotation reversed, "
                    "which after an odd number of half twists doubles the tilt "
                    "(docs/design.md, \"Dive codes and direction\")",
                    half, half == 1 ? "" : "s", n, l, Deg(miss.angle), miss.tau3, at_zero,
                    Deg(k.tilt)));
  throw DesignError(
      DesignError::Kind::kUnreachable,
      fmt::format("{} half twist{} ({} twists) cannot end on the somersault axis with this "
                  "technique: after an odd number of half twists the body faces the other way, "
                  "and the move back (stage 2 reversed) tilts it further instead of back. At l = "
                  "{:.2f} kg m^2/s, L_B ends at best {} from the axis after the move back (tau3 = "
                  "{:.3f} s{}), where the move alone tilts it by {} (kick model). Stopping the "
                  "twist there takes a stop action that is not the reverse of the start (a "
                  "technique's own stop action: Technique::stop, salto design --stop); whole "
                  "twists (an even number of half twists) can be designed with the mirror",
                  half, half == 1 ? "" : "s", n, l, Deg(miss.angle), miss.tau3, at_zero,
                  Deg(k.tilt)));
}

}  // namespace

Design DesignDive(const BodyModel& body, const Technique& technique, const Target& target,
                  const DesignOptions& options) {
  using Kind = DesignError::Kind;
  std::string why;
  if (!options.IsValid(&why)) throw DesignError(Kind::kBadRequest, why);
  CheckTechnique(body, technique);
  if (options.within_ranges)
    if (std::string outside = OutsideRangesOfMotion(technique); !outside.empty())
      throw DesignError(Kind::kBadRequest, "the technique leaves a joint range: " + outside);
  if (!(std::isfinite(target.somersaults) && target.somersaults > 0 && target.somersaults <= 20))
    throw DesignError(Kind::kBadRequest,
                      fmt::format("somersaults must lie in (0, 20]; found {}", target.somersaults));
  if (target.twists < 0 || target.twists > 50)
    throw DesignError(Kind::kBadRequest,
                      fmt::format("twists must lie in 0..50; found {}", target.twists));
  if (!(std::isfinite(target.flight_time) && target.flight_time > 0 && target.flight_time <= 100))
    throw DesignError(Kind::kBadRequest, fmt::format("the flight time must lie in (0, 100] s; "
                                                     "found {}",
                                                     target.flight_time));
  const double I_yy = SomersaultInertia(body, technique);
  const double m = target.somersaults, T = target.flight_time;
  const int half = target.half_twists();
  const double nt = half / 2.0;  // the twists in turns
  const SomersaultDirection direction = target.direction;
  const bool backward = direction == SomersaultDirection::kBackward;
  if (target.plus_half_twist && !technique.HasOwnStop())
    RefuseHalfTwists(body, technique, target, I_yy, options);
  // a contact twist starts at take-off: no pure somersault before it
  const double split = technique.contact_tilt != 0 ? 0 : options.split;
  double l = 0, kick_l = 0, S = 0;
  Timings tm;
  KickEstimate kick;
  bool adjusted = false;
  int simulations = 0;
  const std::string name = fmt::format("designed: {} somersaults{}, {} twist{}, {} s", m,
                                       backward ? " backward" : "", nt, nt == 1 ? "" : "s", T);
  Technique built = technique;  // the technique of the dive: no contact tilt without twists
  if (half == 0 && technique.contact_tilt != 0)
    throw DesignError(Kind::kBadRequest,
                      "a contact twist (a contact tilt) needs at least half a twist");
  if (half == 0) {
    // a layout somersault in the somersault shape: l T / I_yy = 2 pi m
    built.contact_tilt = 0;
    l = kTwoPi * m * I_yy / T;
    kick_l = l;
    tm.tau1 = options.split * T;
    tm.tau5 = T - tm.tau1;
  } else {
    kick = EstimateKick(body, technique);
    const KickEstimate& k = kick;
    if (!k.twisting)
      throw DesignError(Kind::kNoTwist,
                        fmt::format("the move tilts L_B by {} in the kick model, onto an orbit "
                                    "that does not twist",
                                    Deg(k.tilt)));
    if (nt * k.rotation >= kTwoPi * m)
      throw DesignError(
          Kind::kUnreachable,
          fmt::format("with {} twist{} this body makes at least {:.3f} somersaults "
                      "({:.3f} per twist while twisting, the kick-model limit of "
                      "small l); {} is not reachable",
                      nt, nt == 1 ? "" : "s", nt * k.rotation / kTwoPi, k.rotation / kTwoPi, m));
    // the kick model's corollary: 2 pi m + n S = T l / I_yy + 2 n (l T_t) (e_t - e_s)
    kick_l = I_yy * (kTwoPi * m + nt * k.solid_angle - 2 * nt * k.period * (k.e_t - k.e_s)) / T;
    const double l0 = kick_l > 0 ? kick_l : kTwoPi * m * I_yy / T;
    const auto sol = SolveMomentum(body, technique, target, I_yy, l0, options);
    if (!sol || sol->pure_somersault < -kZeroTime) {
      // the core alone makes more than m somersaults at the l the flight time asks for
      std::optional<MinimumFlight> shortest;
      try {
        shortest = MinimumFlightHalfTwists(body, technique, m, half, options, direction);
      } catch (const DesignError& e) {
        // an odd number of half twists that no timing returns: refused with the nearest
        // approach, in degrees
        if (e.kind() == Kind::kNoConvergence && target.plus_half_twist)
          RefuseHalfTwists(body, technique, target, I_yy, options);
        throw;
      }
      const MinimumFlight& mf = *shortest;
      if (mf.flight_time > T && mf.limit != MinimumFlight::Limit::kSolverLimit)
        throw DesignError(
            Kind::kFlightTooShort,
            fmt::format("{} twist{} with {} somersaults need at least {} s of flight with "
                        "moves of {} s ({}); the flight is {} s",
                        nt, nt == 1 ? "" : "s", m, DistinctTimes(mf.flight_time, T).first,
                        technique.StartDuration(), mf.Where(),
                        DistinctTimes(mf.flight_time, T).second));
      throw DesignError(Kind::kNoConvergence,
                        fmt::format("no momentum found for {} somersaults with {} twists in {} s "
                                    "(the shortest flight found is {:.3f} s, {})",
                                    m, nt, T, mf.flight_time, mf.Where()));
    }
    simulations += sol->simulations;
    double pure = sol->pure_somersault;
    pure = std::max(pure, 0.0);
    if (pure <= kZeroTime) pure = 0;
    l = sol->l;
    adjusted = sol->core.return_adjusted;
    tm.tau1 = split * pure;
    tm.tau2 = sol->core.tau2;
    tm.tau3 = sol->core.tau3;
    tm.tau4 = sol->core.tau4;
    tm.tau5 = pure - tm.tau1;
    S = sol->core.solid_angle;
  }
  Design d(BuildDive(body, built, l, tm, name, direction));
  // the flight is the requested T_air to the last bit (the stage sum may round 1 ulp off; a
  // move ending within that of the end is what the dive-file loader accepts)
  if (std::abs(d.dive.duration - T) <= 1e-13 * T) d.dive.duration = T;
  d.target = target;
  d.l = l;
  d.timings = tm;
  d.return_adjusted = adjusted;
  d.kick = kick;
  d.kick_l = kick_l;
  d.terms.S = S;
  d.simulations = simulations;
  d.check = Simulate(d.dive, SimulateOptions{});
  ++d.simulations;
  const SimulationResult& c = d.check;
  d.somersault_error = c.angles.somersault - kTwoPi * m;
  d.twist_error = std::abs(TwistDone(c)) - kPi * half;
  d.off_axis = std::hypot(c.L_B.x(), c.L_B.z()) / d.l;
  if (half > 0) {
    // master-formula terms from the check's stages: the mean energy of one interval, or the
    // time-weighted mean of the intervals an action with several moves is split into
    auto stage_energy = [&](double start, double end) {
      for (const IntervalSummary& iv : c.intervals)
        if (std::abs(iv.start - start) <= 1e-9 && std::abs(iv.end - end) <= 1e-9)
          return iv.mean_energy;
      double sum = 0, covered = 0;
      for (const IntervalSummary& iv : c.intervals)
        if (iv.start >= start - 1e-9 && iv.end <= end + 1e-9) {
          sum += iv.mean_energy * (iv.end - iv.start);
          covered += iv.end - iv.start;
        }
      return covered > 0 && std::abs(covered - (end - start)) <= 1e-9 ? sum / covered
                                                                      : std::nan("");
    };
    MasterFormulaTerms& f = d.terms;
    const double t2 = tm.tau1 + tm.tau2, t3 = t2 + tm.tau3, t4 = t3 + tm.tau4;
    f.E_s = d.l * d.l / (2 * I_yy);
    f.E2_mean = tm.tau2 > 0 ? stage_energy(tm.tau1, t2) : f.E_s;  // no stage 2: no term
    f.E_t = stage_energy(t2, t3);
    f.E4_mean = stage_energy(t3, t4);
    f.dynamic = theory::MasterFormulaDynamicPhase(
        {d.l, T, f.E_s, tm.tau2, f.E2_mean, tm.tau3, f.E_t, tm.tau4, f.E4_mean});
    f.S_minus = kTwoPi * m + nt * f.S - f.dynamic;
  }
  if (!(std::abs(d.somersault_error) <= kContractTolerance &&
        std::abs(d.twist_error) <= kContractTolerance && d.off_axis <= kContractTolerance &&
        std::abs(c.angles.tilt) <= kContractTolerance))
    throw DesignError(
        Kind::kNoConvergence,
        fmt::format("the designed dive misses by more than {} rad when simulated with the default "
                    "options: somersault {:.3g} rad, twist {:.3g} rad, {:.3g} rad off the axis "
                    "(the pure somersault after the twist, tau5 = {:.3f} s at l = {:.1f} kg "
                    "m^2/s, amplifies integration errors: it rotates about the unstable middle "
                    "axis; a larger split moves it before the twist)",
                    kContractTolerance, d.somersault_error, d.twist_error, d.off_axis, tm.tau5, l));
  return d;
}

}  // namespace salto::design
