#include "salto/design/optimise.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/random/mersenne_twister.hpp>
#include <boost/random/uniform_01.hpp>
#include <cmath>
#include <limits>
#include <mutex>
#include <nlopt.hpp>
#include <numbers>
#include <set>

#include "design/first_design.hpp"

namespace salto::design {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = kPi / 180;

bool EndsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

// "left_x" <-> "right_x"; empty for a coordinate without a side
std::string Partner(const std::string& c) {
  if (c.rfind("left_", 0) == 0) return "right_" + c.substr(5);
  if (c.rfind("right_", 0) == 0) return "left_" + c.substr(6);
  return {};
}

const ShapeChange* FindChange(const Technique& t, const std::string& c) {
  for (const ShapeChange& s : t.changes)
    if (s.coordinate == c) return &s;
  return nullptr;
}

// How the parameter vector x maps onto a technique (and the split).
struct Layout {
  enum class Kind { kTo, kFrom, kMoveTime, kSplit, kDuration, kAt };
  struct Slot {
    Kind kind;
    std::vector<std::string> coordinates;  // the coordinates it sets (two for a shared from)
  };
  Technique base;  // with a change for every free coordinate
  std::vector<Slot> slots;
  std::vector<OptimiseParameter> parameters;  // with the initial values
  double fixed_split = 0;
  bool each = false;              // MoveTiming::kEach: the free coordinates' moves in `start`
  std::vector<std::string> free;  // the free coordinates, in order
  bool fixed_moves = false;       // a coordinate that is not free moves (over move_time)

  int size() const { return static_cast<int>(slots.size()); }

  // x in the parameters' units
  Technique TechniqueAt(const std::vector<double>& x, double* split) const {
    Technique t = base;
    *split = fixed_split;
    std::vector<double> at(free.size(), 0.0), duration(free.size(), base.move_time);
    auto index = [&](const std::string& c) {
      return std::find(free.begin(), free.end(), c) - free.begin();
    };
    for (size_t i = 0; i < slots.size(); ++i) {
      const Slot& s = slots[i];
      switch (s.kind) {
        case Kind::kMoveTime:
          t.move_time = x[i];
          break;
        case Kind::kSplit:
          *split = x[i];
          break;
        case Kind::kDuration:
          duration[index(s.coordinates[0])] = x[i];
          break;
        case Kind::kAt:
          at[index(s.coordinates[0])] = x[i];
          break;
        case Kind::kTo:
        case Kind::kFrom:
          for (ShapeChange& c : t.changes)
            if (std::find(s.coordinates.begin(), s.coordinates.end(), c.coordinate) !=
                s.coordinates.end())
              (s.kind == Kind::kTo ? c.to : c.from) = x[i];
          break;
      }
    }
    if (each) {
      // each free coordinate that changes moves on its own in the start action; the action
      // starts with its earliest move (or with the fixed coordinates' moves at 0)
      double earliest = fixed_moves ? 0.0 : std::numeric_limits<double>::infinity();
      for (size_t k = 0; k < free.size(); ++k)
        for (const ShapeChange& c : t.changes)
          if (c.coordinate == free[k] && c.to != c.from) earliest = std::min(earliest, at[k]);
      for (size_t k = 0; k < free.size(); ++k)
        for (ShapeChange& c : t.changes)
          if (c.coordinate == free[k] && c.to != c.from) {
            t.start.push_back({c.coordinate, c.to, at[k] - earliest, duration[k], t.profile});
            c.to = c.from;
          }
    }
    return t;
  }
  std::vector<double> FromUnit(const std::vector<double>& u) const {
    std::vector<double> x(u.size());
    for (size_t i = 0; i < u.size(); ++i)
      x[i] = parameters[i].lo + std::clamp(u[i], 0.0, 1.0) * (parameters[i].hi - parameters[i].lo);
    return x;
  }
  std::vector<double> ToUnit(const std::vector<double>& x) const {
    std::vector<double> u(x.size());
    for (size_t i = 0; i < x.size(); ++i) {
      const double w = parameters[i].hi - parameters[i].lo;
      u[i] = w > 0 ? std::clamp((x[i] - parameters[i].lo) / w, 0.0, 1.0) : 0.0;
    }
    return u;
  }
};

JointRange RangeOf(const OptimiseOptions& o, const std::string& c) {
  for (const auto& [name, r] : o.bounds)
    if (name == c) return r;
  return DefaultJointRange(c).value();  // checked by IsValid
}

Layout MakeLayout(const Technique& base, const OptimiseOptions& o, bool with_split) {
  Layout layout;
  layout.base = base;
  layout.fixed_split = o.design.split;
  layout.each = o.move_timing == MoveTiming::kEach;
  layout.free = o.free;
  const std::set<std::string> free(o.free.begin(), o.free.end());
  for (const ShapeChange& c : base.changes)
    layout.fixed_moves = layout.fixed_moves || (c.from != c.to && !free.count(c.coordinate));
  for (const std::string& c : o.free) {
    if (FindChange(layout.base, c)) continue;
    // a coordinate the base holds at 0: it starts where its partner starts (a symmetric S0)
    const ShapeChange* p = FindChange(layout.base, Partner(c));
    const double from = p && !free.count(Partner(c)) ? p->from : 0;
    layout.base.changes.push_back({c, from, from});
  }
  std::set<std::string> shared;
  for (const std::string& c : o.free) {
    const JointRange r = RangeOf(o, c);
    const ShapeChange* s = FindChange(layout.base, c);
    layout.slots.push_back({Layout::Kind::kTo, {c}});
    layout.parameters.push_back({c + ".to", r.lo, r.hi, std::clamp(s->to, r.lo, r.hi), "rad"});
    const std::string p = Partner(c);
    if (!p.empty() && free.count(p) && !shared.count(p)) {
      shared.insert(c);
      const JointRange rp = RangeOf(o, p);
      const double lo = std::max(r.lo, rp.lo), hi = std::max(lo, std::min(r.hi, rp.hi));
      const std::string name = c.substr(c.find('_') + 1) + ".from";
      layout.slots.push_back({Layout::Kind::kFrom, {c, p}});
      layout.parameters.push_back({name, lo, hi, std::clamp(s->from, lo, hi), "rad"});
    }
  }
  const double base_time = std::clamp(base.move_time, o.min_move_time, o.max_move_time);
  if (layout.each) {
    // each move's duration, and its start relative to the first free coordinate's: at most one
    // longest move apart, so that two moves can follow each other or overlap in any way
    for (size_t k = 0; k < o.free.size(); ++k) {
      const std::string& c = o.free[k];
      layout.slots.push_back({Layout::Kind::kDuration, {c}});
      layout.parameters.push_back(
          {c + ".duration", o.min_move_time, o.max_move_time, base_time, "s"});
      if (k == 0) continue;
      layout.slots.push_back({Layout::Kind::kAt, {c}});
      layout.parameters.push_back({c + ".at", -o.max_move_time, o.max_move_time, 0.0, "s"});
    }
  }
  if (!layout.each || layout.fixed_moves) {
    layout.slots.push_back({Layout::Kind::kMoveTime, {}});
    layout.parameters.push_back({"move_time", o.min_move_time, o.max_move_time, base_time, "s"});
  }
  if (with_split) {
    layout.slots.push_back({Layout::Kind::kSplit, {}});
    layout.parameters.push_back({"split", 0, 1, o.design.split, "share"});
  }
  return layout;
}

// One evaluation's outcome.
struct Value {
  bool feasible = false;
  double value = kNaN;
};

enum class Stage { kKick, kMinFlight, kDesign };
const char* StageName(Stage s) {
  return s == Stage::kKick ? "kick" : s == Stage::kMinFlight ? "min_flight" : "design";
}

// Everything one optimisation shares; Evaluate is a pure function of its arguments.
struct Problem {
  const BodyModel& body;
  const OptimiseOptions& options;
  Layout layout;
  Stage stage;
  int twists;
  Objective objective;  // for kDesign

  Value Evaluate(const std::vector<double>& x) const {
    double split = 0;
    const Technique t = layout.TechniqueAt(x, &split);
    try {
      if (stage == Stage::kKick || stage == Stage::kMinFlight) {
        const KickEstimate k = EstimateKick(body, t);
        if (!k.twisting || !std::isfinite(k.rotation)) return {};
        const double per_twist = k.rotation / (2 * kPi);  // somersaults per twist, kick limit
        if (stage == Stage::kKick) return {per_twist > 0, per_twist};
        // the kick model's rate is that of the straight path S0 -> S1; moves of their own timing
        // take another path, so with MoveTiming::kEach it bounds nothing
        if (!layout.each && twists * per_twist >= options.target.somersaults) return {};
        const MinimumFlight f = FindMinimumFlight(body, t, options.target.somersaults, twists,
                                                  options.design, options.target.direction);
        return {std::isfinite(f.flight_time), f.flight_time};
      }
      DesignOptions d = options.design;
      d.split = split;
      Target target = options.target;
      target.twists = twists;
      const Design design = DesignDive(body, t, target, d);
      switch (objective) {
        case Objective::kTilt:
          return {true, design.check.max_tilt};
        case Objective::kMomentum:
          return {true, design.l};
        case Objective::kEffort:
          return {true, Effort(t, design.timings.tau2, design.timings.tau4)};
        case Objective::kEntryError:
        case Objective::kTwists: {
          TimingErrorOptions e;
          e.sigma = options.robust_sigma;
          e.samples = options.robust_samples;
          e.seed = options.seed;
          return {true, SimulateTimingErrors(body, t, design, e, {1, {}}).mean};
        }
      }
    } catch (const DesignError&) {
    } catch (const SimulationError&) {
    } catch (const std::invalid_argument&) {
    }
    return {};
  }
};

// Counts evaluations for the progress callback (serialised; never changes results).
class Progress {
 public:
  Progress(const ProgressFn& fn, std::size_t total) : fn_(fn), total_(total) {}
  void Tick() {
    if (!fn_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    total_ = std::max(total_, done_);
    fn_(done_, total_);
  }
  void Expect(std::size_t more) {
    std::lock_guard<std::mutex> lock(mutex_);
    total_ = std::max(total_, done_ + more);
  }

 private:
  const ProgressFn& fn_;
  std::mutex mutex_;
  std::size_t done_ = 0, total_;
};

struct Evaluated {
  std::vector<double> x;
  Value v;
  int run = -1;
};

// The outcome of one global + local search.
struct SearchResult {
  std::vector<Evaluated> evaluations;  // global points in order, then each local run in order
  int best = -1;                       // index of the best feasible evaluation
};

bool Better(const Value& a, const Value& b) {
  return a.feasible && (!b.feasible || a.value < b.value);
}

// One local run in the unit box from u0 (feasible with value f0). NLopt's BOBYQA (Powell 2009:
// quadratic models in a trust region, bound constraints, no derivatives): the objectives are
// smooth where the designer succeeds, and the bounds are the only constraints left once the
// designer has met the equality constraints. Infeasible points get a constant above the start's
// value, so the trust region shrinks back into the feasible set.
std::vector<Evaluated> LocalRun(const Problem& p, const std::vector<double>& u0, double f0, int run,
                                Progress* progress) {
  const int d = p.layout.size();
  std::vector<Evaluated> evaluations;
  const double penalty = f0 + std::abs(f0) + 1;
  struct Context {
    const Problem& p;
    std::vector<Evaluated>* out;
    double penalty;
    int run;
    Progress* progress;
  } context{p, &evaluations, penalty, run, progress};
  auto f = [](const std::vector<double>& u, std::vector<double>& /*grad*/, void* data) {
    Context& c = *static_cast<Context*>(data);
    const std::vector<double> x = c.p.layout.FromUnit(u);
    const Value v = c.p.Evaluate(x);
    c.out->push_back({x, v, c.run});
    c.progress->Tick();
    return v.feasible ? v.value : c.penalty;
  };
  // BOBYQA needs two parameters at least; COBYLA takes one
  nlopt::opt opt(d >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_COBYLA, d);
  opt.set_lower_bounds(std::vector<double>(d, 0.0));
  opt.set_upper_bounds(std::vector<double>(d, 1.0));
  opt.set_min_objective(f, &context);
  opt.set_xtol_abs(p.options.xtol);
  opt.set_ftol_rel(1e-10);
  opt.set_maxeval(p.options.local_evaluations);
  opt.set_initial_step(0.1);
  std::vector<double> u = u0;
  double fu = 0;
  try {
    opt.optimize(u, fu);
  } catch (const nlopt::roundoff_limited&) {
    // no further progress possible in floating point: the evaluations so far stand
  }
  return evaluations;
}

// Global points, then local runs from the best distinct feasible ones. `extra` are added to the
// global points (after the base technique's, before the random ones).
SearchResult Search(const Problem& p, const std::vector<std::vector<double>>& extra,
                    const ParallelOptions& parallel, Progress* progress) {
  const Layout& L = p.layout;
  const int d = L.size();
  const int n_points = p.options.global_points > 0 ? p.options.global_points : 8 * (d + 1);
  std::vector<std::vector<double>> points;
  std::vector<double> x0;
  for (const OptimiseParameter& q : L.parameters) x0.push_back(q.value);
  points.push_back(x0);
  for (const auto& x : extra) points.push_back(x);
  boost::random::mt19937_64 gen(p.options.seed);
  boost::random::uniform_01<double> uniform;
  while (static_cast<int>(points.size()) < n_points) {
    std::vector<double> u(d);
    for (double& ui : u) ui = uniform(gen);
    points.push_back(L.FromUnit(u));
  }
  progress->Expect(points.size() + p.options.local_starts * p.options.local_evaluations);
  SearchResult r;
  r.evaluations.resize(points.size());
  ParallelFor(points.size(), {parallel.threads, {}}, [&](std::size_t i) {
    r.evaluations[i] = {points[i], p.Evaluate(points[i]), -1};
    progress->Tick();
  });
  // the starts: best first, ties by index, distinct in the unit box
  std::vector<int> order;
  for (int i = 0; i < static_cast<int>(points.size()); ++i)
    if (r.evaluations[i].v.feasible) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return r.evaluations[a].v.value < r.evaluations[b].v.value;
  });
  std::vector<int> starts;
  for (int i : order) {
    if (static_cast<int>(starts.size()) >= p.options.local_starts) break;
    bool distinct = true;
    for (int s : starts) {
      const auto a = L.ToUnit(points[i]), b = L.ToUnit(points[s]);
      double dist = 0;
      for (int k = 0; k < d; ++k) dist = std::max(dist, std::abs(a[k] - b[k]));
      distinct = distinct && dist > 0.05;
    }
    if (distinct) starts.push_back(i);
  }
  std::vector<std::vector<Evaluated>> runs(starts.size());
  ParallelFor(starts.size(), {parallel.threads, {}}, [&](std::size_t k) {
    const Evaluated& s = r.evaluations[starts[k]];
    runs[k] = LocalRun(p, L.ToUnit(s.x), s.v.value, static_cast<int>(k), progress);
  });
  for (auto& run : runs)
    for (auto& e : run) r.evaluations.push_back(std::move(e));
  for (int i = 0; i < static_cast<int>(r.evaluations.size()); ++i)
    if (Better(r.evaluations[i].v, r.best < 0 ? Value{} : r.evaluations[r.best].v)) r.best = i;
  return r;
}

void Record(const SearchResult& s, Stage stage, int twists, std::vector<OptimiseEvaluation>* out) {
  double best = kNaN;
  for (const Evaluated& e : s.evaluations) {
    if (e.v.feasible && !(e.v.value >= best)) best = e.v.value;
    out->push_back({StageName(stage), twists, e.run >= 0, e.run, e.v.feasible,
                    e.v.feasible ? e.v.value : kNaN, best, e.x});
  }
}

std::vector<OptimiseParameter> ParametersAt(const Layout& L, const std::vector<double>& x) {
  std::vector<OptimiseParameter> p = L.parameters;
  for (size_t i = 0; i < p.size(); ++i) p[i].value = x[i];
  return p;
}

}  // namespace

std::optional<JointRange> DefaultJointRange(std::string_view coordinate) {
  const RangeOfMotion* r = RangeOfMotionOf(coordinate);
  if (!r) return std::nullopt;
  return JointRange{r->lo_deg * kDeg, r->hi_deg * kDeg};
}

const char* ObjectiveName(Objective objective) {
  switch (objective) {
    case Objective::kTwists:
      return "twists";
    case Objective::kTilt:
      return "tilt";
    case Objective::kMomentum:
      return "momentum";
    case Objective::kEffort:
      return "effort";
    case Objective::kEntryError:
      return "entry_error";
  }
  return "?";
}

std::optional<Objective> ObjectiveNamed(std::string_view name) {
  for (Objective o : {Objective::kTwists, Objective::kTilt, Objective::kMomentum,
                      Objective::kEffort, Objective::kEntryError})
    if (name == ObjectiveName(o)) return o;
  return std::nullopt;
}

namespace {

// c_p of a profile: int_0^1 (dp/ds)^2 ds for the move's shape p(s)
double ProfileConstant(Profile p) {
  return p == Profile::kCosine ? kPi * kPi / 8 : p == Profile::kQuintic ? 10.0 / 7 : 1.0;
}

// sum c_p d^2 / D over the moves of an action (in order of their starts per coordinate) from the
// angles in *angle, which it moves on; `scale` stretches every duration
double ActionEffort(std::vector<ActionMove> moves, double scale,
                    std::vector<std::pair<std::string, double>>* angle) {
  std::stable_sort(moves.begin(), moves.end(),
                   [](const ActionMove& a, const ActionMove& b) { return a.at < b.at; });
  double sum = 0;
  for (const ActionMove& m : moves) {
    auto it = std::find_if(angle->begin(), angle->end(),
                           [&](const auto& a) { return a.first == m.coordinate; });
    if (it == angle->end()) it = angle->insert(angle->end(), {m.coordinate, 0.0});
    const double d = m.to - it->second;
    sum += ProfileConstant(m.profile) * d * d / (m.duration * scale);
    it->second = m.to;
  }
  return sum;
}

}  // namespace

double Effort(const Technique& technique, double tau2, double tau4) {
  if (technique.start.empty() && technique.stop.empty()) {
    double sum = 0;
    for (const ShapeChange& s : technique.changes) sum += (s.to - s.from) * (s.to - s.from);
    return ProfileConstant(technique.profile) * sum * (1 / tau2 + 1 / tau4);
  }
  // the start action as moves (the changes over move_time at 0), then the stop action: its
  // own, or the start mirrored, whose moves have the start's sizes and durations
  std::vector<ActionMove> start = technique.start;
  std::vector<std::pair<std::string, double>> angle;
  for (const ShapeChange& c : technique.changes) {
    angle.push_back({c.coordinate, c.from});
    if (c.to != c.from)
      start.push_back({c.coordinate, c.to, 0, technique.move_time, technique.profile});
  }
  const double start_length = technique.StartDuration();
  const double first = ActionEffort(start, tau2 / start_length, &angle);
  if (technique.stop.empty()) return first * (1 + tau2 / tau4);
  return first + ActionEffort(technique.stop, tau4 / technique.StopDuration(), &angle);
}

const char* MoveTimingName(MoveTiming timing) {
  return timing == MoveTiming::kShared ? "shared" : "each";
}

std::optional<MoveTiming> MoveTimingNamed(std::string_view name) {
  for (MoveTiming t : {MoveTiming::kShared, MoveTiming::kEach})
    if (name == MoveTimingName(t)) return t;
  return std::nullopt;
}

bool OptimiseOptions::IsValid(const BodyModel& body, const Technique& base,
                              std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  const Target& t = target;
  if (!(std::isfinite(t.somersaults) && t.somersaults > 0 && t.somersaults <= 20))
    return fail(fmt::format("the somersaults must lie in (0, 20]; found {}", t.somersaults));
  if (!(std::isfinite(t.flight_time) && t.flight_time > 0 && t.flight_time <= 100))
    return fail(fmt::format("the flight time must lie in (0, 100] s; found {}", t.flight_time));
  if (objective != Objective::kTwists && (t.twists < 1 || t.twists > 50))
    return fail(fmt::format("the {} objective needs 1..50 twists; found {}",
                            ObjectiveName(objective), t.twists));
  if (free.empty()) return fail("give at least one free coordinate");
  std::set<std::string> seen;
  for (const std::string& c : free) {
    if (body.FindCoordinate(c) < 0)
      return fail(fmt::format("free coordinate '{}': the body has no such coordinate", c));
    if (!seen.insert(c).second) return fail(fmt::format("free coordinate '{}' is named twice", c));
    bool given = false;
    for (const auto& b : bounds) given = given || b.first == c;
    if (!given && !DefaultJointRange(c))
      return fail(fmt::format(
          "free coordinate '{}' has no default joint range: give its bounds (COORD=LO:HI)", c));
  }
  std::set<std::string> bounded;
  for (const auto& [c, r] : bounds) {
    if (!seen.count(c))
      return fail(fmt::format("bounds for '{}', which is not a free coordinate", c));
    if (!bounded.insert(c).second) return fail(fmt::format("bounds for '{}' given twice", c));
    if (!(std::isfinite(r.lo) && std::isfinite(r.hi) && r.lo <= r.hi && r.hi - r.lo <= 4 * kPi))
      return fail(fmt::format(
          "bounds for '{}': expected LO <= HI, finite, at most 720 deg apart; found {:g}:{:g} deg",
          c, r.lo / kDeg, r.hi / kDeg));
  }
  if (!(std::isfinite(min_move_time) && min_move_time > 0 && min_move_time <= max_move_time &&
        max_move_time <= 2))
    return fail(
        fmt::format("the move times must satisfy 0 < min <= max <= 2 s; found min {} s, max {} s",
                    min_move_time, max_move_time));
  if (!(std::isfinite(robust_sigma) && robust_sigma >= 0 && robust_sigma <= 0.2))
    return fail(
        fmt::format("the timing error must lie in [0, 200] ms; found {} ms", robust_sigma * 1e3));
  if (objective == Objective::kEntryError && robust_sigma == 0)
    return fail("the entry-error objective needs a timing error (robust sigma > 0)");
  if (robust_samples < 1 || robust_samples > 10000)
    return fail(fmt::format("the Monte Carlo samples must be 1..10000; found {}", robust_samples));
  if (global_points < 0 || global_points > 100000)
    return fail(fmt::format("the global points must be 0..100000; found {}", global_points));
  if (local_starts < 0 || local_starts > 100)
    return fail(fmt::format("the local starts must be 0..100; found {}", local_starts));
  if (local_evaluations < 1 || local_evaluations > 100000)
    return fail(
        fmt::format("the local evaluations must be 1..100000; found {}", local_evaluations));
  if (!(std::isfinite(xtol) && xtol > 0 && xtol < 1))
    return fail(fmt::format("the parameter tolerance must lie in (0, 1); found {}", xtol));
  if (max_twists < 1 || max_twists > 50)
    return fail(fmt::format("the most twists to try must be 1..50; found {}", max_twists));
  // the base may hold every coordinate (a body from a file): only the candidates must move one
  for (const ShapeChange& c : base.changes)
    if (body.FindCoordinate(c.coordinate) < 0)
      return fail(
          fmt::format("the base technique names '{}', which the body does not have", c.coordinate));
  if (!(std::isfinite(base.move_time) && base.move_time > 0))
    return fail(fmt::format("the base move time must be positive; found {}", base.move_time));
  return design.IsValid(error);
}

OptimiseResult Optimise(const BodyModel& body, const Technique& base,
                        const OptimiseOptions& options, const ParallelOptions& parallel) {
  using Kind = DesignError::Kind;
  std::string why;
  if (!options.IsValid(body, base, &why)) throw DesignError(Kind::kBadRequest, why);
  if (options.target.plus_half_twist) {
    // the optimiser's techniques return with the start action mirrored: the designer's answer
    // for the base technique says why (and by how much) that cannot end an odd number of half
    // twists on the axis
    const int half = options.target.half_twists();
    const Layout L = MakeLayout(base, options, false);
    std::vector<double> x0;
    for (const OptimiseParameter& q : L.parameters) x0.push_back(q.value);
    double split = 0;
    std::string count = fmt::format("{} half twists ({} twists)", half, half / 2.0);
    bool designed = false;
    try {
      DesignDive(body, L.TechniqueAt(x0, &split), options.target, options.design);
      designed = true;
    } catch (const DesignError& e) {
      // the designer's refusal of the half twists, with its numbers; not another reason
      if (e.kind() == Kind::kUnreachable &&
          std::string(e.what()).find("half twists") != std::string::npos)
        count = e.what();
    }
    throw DesignError(
        Kind::kUnreachable,
        designed ? fmt::format("{}: the optimiser searches whole twists only (the shortest "
                               "flight for n twists counts whole twists; docs/optimise.md, "
                               "\"Limits\")",
                               count)
                 : fmt::format("the optimiser's techniques return with the start action "
                               "mirrored, and odd half twists are not designable with it "
                               "(docs/optimise.md, \"Limits\"): {}",
                               count));
  }
  Progress progress(parallel.progress, 0);
  std::vector<OptimiseEvaluation> history;
  std::vector<TwistsStep> steps;
  const double m = options.target.somersaults;
  const double T = options.target.flight_time;
  const bool robust = options.robust_sigma > 0;

  int n = options.target.twists;
  std::vector<double> best_x;  // the best technique for the final stage's start
  std::vector<std::pair<double, std::vector<double>>> landing;  // kTwists: (min flight, x)
  std::optional<Design> designed_at_t;        // kTwists without robust: the final design
  std::optional<DesignError> design_failure;  // the first design at T that failed
  double best_value = kNaN;
  Layout twist_layout = MakeLayout(base, options, false);
  // With moves of their own timing, the shared timing is a point of the larger space: its
  // optimum, searched first, is added to every stage's global points, so that the own timings
  // start from it (and end no worse than it wherever the later search keeps it).
  std::optional<OptimiseResult> shared;
  if (options.move_timing == MoveTiming::kEach) {
    OptimiseOptions o = options;
    o.move_timing = MoveTiming::kShared;
    try {
      shared.emplace(Optimise(body, base, o, {parallel.threads, {}}));
      for (OptimiseEvaluation& e : shared->history) {
        e.stage = "shared_" + e.stage;
        history.push_back(std::move(e));
      }
    } catch (const DesignError&) {
      // no shared timing lands: the own timings search alone
    }
  }
  // the shared optimum in a layout of the own timings (durations its move time, offsets 0)
  auto shared_point = [&](const Layout& L) {
    std::vector<std::vector<double>> points;
    if (!shared) return points;
    double move_time = base.move_time;
    for (const OptimiseParameter& q : shared->parameters)
      if (q.name == "move_time") move_time = q.value;
    std::vector<double> x;
    for (const OptimiseParameter& q : L.parameters) {
      double v = q.value;
      for (const OptimiseParameter& r : shared->parameters)
        if (r.name == q.name) v = r.value;
      if (EndsWith(q.name, ".duration")) v = move_time;
      if (EndsWith(q.name, ".at")) v = 0;
      x.push_back(std::clamp(v, q.lo, q.hi));
    }
    points.push_back(x);
    return points;
  };
  // the kick model's least somersaults per twist (stage "kick", run once when needed)
  std::optional<SearchResult> kick;
  auto kick_search = [&]() -> const SearchResult& {
    if (!kick) {
      Problem p{body, options, twist_layout, Stage::kKick, 0, options.objective};
      kick = Search(p, {}, parallel, &progress);
      Record(*kick, Stage::kKick, 0, &history);
      if (kick->best < 0)
        throw DesignError(Kind::kNoTwist,
                          "no technique in the parameter ranges starts a twisting orbit");
    }
    return *kick;
  };
  // the shortest flight for n twists (stage "min_flight"), the kick optimum among the global
  // points; returns the techniques that land in T, the shortest flight first
  auto landing_at = [&](int twists, TwistsStep* step) {
    const SearchResult& k = kick_search();
    Problem p{body, options, twist_layout, Stage::kMinFlight, twists, options.objective};
    std::vector<std::vector<double>> extra = {k.evaluations[k.best].x};
    for (auto& x : shared_point(twist_layout)) extra.push_back(std::move(x));
    const SearchResult s = Search(p, extra, parallel, &progress);
    Record(s, Stage::kMinFlight, twists, &history);
    *step = {twists, kNaN, false};
    if (s.best >= 0) {
      step->min_flight = s.evaluations[s.best].v.value;
      step->lands = step->min_flight <= T;
    }
    std::vector<std::pair<double, std::vector<double>>> lands;
    for (const Evaluated& e : s.evaluations)
      if (e.v.feasible && e.v.value <= T) lands.push_back({e.v.value, e.x});
    std::stable_sort(lands.begin(), lands.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    return lands;
  };
  if (options.objective == Objective::kTwists) {
    // the kick model's least somersaults per twist bounds n from above: n r < m
    const SearchResult& k = kick_search();
    const double r = k.evaluations[k.best].v.value;
    // with moves of their own timing the straight path's bound is a guess: one more is tried
    const int n_kick = std::min(
        options.max_twists, static_cast<int>(std::ceil(m / r)) - 1 + (twist_layout.each ? 1 : 0));
    // from the kick bound down: the first n with a technique that lands, whose shortest flight
    // fits T and (without --robust, which designs in its own stage) whose design at T succeeds
    for (n = n_kick; n >= 1; --n) {
      TwistsStep step;
      landing = landing_at(n, &step);
      if (!landing.empty() && !robust) {
        Target target = options.target;
        target.twists = n;
        detail::FirstDesignResult first = detail::FirstDesign(
            landing.size(),
            [&](std::size_t i) {
              double split = 0;
              const Technique t = twist_layout.TechniqueAt(landing[i].second, &split);
              return DesignDive(body, t, target, options.design);
            },
            parallel.threads);
        step.designed = first.design.has_value();
        if (step.designed) {
          landing = {landing[first.index]};
          designed_at_t.emplace(std::move(*first.design));
        } else if (!design_failure) {
          design_failure = first.first_error;
        }
      } else {
        step.designed = !landing.empty();
      }
      steps.push_back(step);
      if (step.designed) {
        best_x = landing.front().second;
        best_value = landing.front().first;
        break;
      }
    }
    if (n < 1 && design_failure) throw *design_failure;
    if (n < 1) {
      std::string tried;
      for (const TwistsStep& s : steps)
        tried += fmt::format(
            "{}{} twist{}: {}", tried.empty() ? "" : "; ", s.twists, s.twists == 1 ? "" : "s",
            std::isfinite(s.min_flight) ? fmt::format("at least {:.3f} s", s.min_flight)
                                        : std::string("none found"));
      throw DesignError(
          Kind::kFlightTooShort,
          fmt::format("no technique in the ranges lands even 1 twist with {} somersaults in {} s "
                      "(the shortest flights found: {})",
                      m, T, tried.empty() ? "none" : tried));
    }
  }

  OptimiseResult* out = nullptr;
  std::optional<OptimiseResult> result;
  Layout layout = twist_layout;
  std::vector<double> x = best_x;
  double value = best_value;
  if (options.objective != Objective::kTwists || robust) {
    const Objective objective =
        options.objective == Objective::kTwists ? Objective::kEntryError : options.objective;
    layout = MakeLayout(base, options, objective == Objective::kEntryError);
    std::vector<std::vector<double>> extra;
    if (!best_x.empty()) {
      std::vector<double> start = best_x;
      if (objective == Objective::kEntryError) start.push_back(options.design.split);
      extra.push_back(start);
    }
    for (auto& x : shared_point(layout)) extra.push_back(std::move(x));
    Problem p{body, options, layout, Stage::kDesign, n, objective};
    SearchResult s = Search(p, extra, parallel, &progress);
    Record(s, Stage::kDesign, n, &history);
    if (s.best < 0 && options.objective != Objective::kTwists) {
      // no global point lands n twists (the region that does can be small): find one as
      // --maximise twists does, by the kick model and the shortest flight, and start from it
      TwistsStep step;
      const auto lands = landing_at(n, &step);
      if (lands.empty())
        throw DesignError(
            Kind::kFlightTooShort,
            fmt::format(
                "no technique in the ranges lands {} twist{} with {} somersaults in {} s "
                "({})",
                n, n == 1 ? "" : "s", m, T,
                std::isfinite(step.min_flight)
                    ? fmt::format("the shortest flight found for them is {:.3f} s", step.min_flight)
                    : std::string("none of the techniques tried makes them")));
      std::vector<double> start = lands.front().second;
      if (objective == Objective::kEntryError) start.push_back(options.design.split);
      s = Search(p, {start}, parallel, &progress);
      Record(s, Stage::kDesign, n, &history);
    }
    if (s.best < 0)
      throw DesignError(
          Kind::kFlightTooShort,
          fmt::format("no technique in the ranges lands {} twist{} with {} somersaults in {} s", n,
                      n == 1 ? "" : "s", m, T));
    x = s.evaluations[s.best].x;
    value = s.evaluations[s.best].v.value;
  }
  Target target = options.target;
  target.twists = n;
  double split = 0;
  Technique technique = layout.TechniqueAt(x, &split);
  DesignOptions d = options.design;
  d.split = split;
  if (options.objective == Objective::kTwists && !robust) {
    result.emplace(std::move(*designed_at_t));  // designed in the search for n
  } else {
    result.emplace(DesignDive(body, technique, target, d));
  }
  out = &*result;
  out->technique = technique;
  out->split = split;
  out->parameters = ParametersAt(layout, x);
  out->objective = options.objective;
  out->value = value;
  out->history = std::move(history);
  out->evaluations = static_cast<int>(out->history.size());
  out->twists_steps = std::move(steps);
  if (robust) {
    TimingErrorOptions e;
    e.sigma = options.robust_sigma;
    e.samples = options.robust_samples;
    e.seed = options.seed;
    out->timing_errors = SimulateTimingErrors(body, technique, out->design, e, parallel);
  }
  return std::move(*result);
}

}  // namespace salto::design
