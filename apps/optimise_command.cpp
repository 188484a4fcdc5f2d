// salto optimise: the technique optimiser (include/salto/design/optimise.hpp, docs/optimise.md).
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>

#include "command.hpp"
#include "design_inputs.hpp"
#include "progress.hpp"
#include "salto/design/dive_code.hpp"
#include "salto/design/optimise.hpp"
#include "salto/io/dive_file.hpp"
#include "salto/units.hpp"

namespace salto::cli {
namespace {

struct OptimiseArgs {
  std::string body;
  double somersaults = NAN;  // NaN: not given
  int twists = -1;           // -1: not given
  std::string code, direction;
  double flight_time = 0;
  std::string maximise, minimise;
  std::string move_timing = "shared";
  std::vector<std::string> free, bounds;
  double robust_ms = 0;
  design::OptimiseOptions options;
  int threads = 0;
  bool no_progress = false;
  std::string out, history, name;
  bool json = false, quiet = false;
};

// COORD=LO:HI in degrees
std::pair<std::string, design::JointRange> ParseBounds(const std::string& item) {
  const size_t eq = item.find('='), colon = eq == std::string::npos ? eq : item.find(':', eq);
  auto bad = [&] {
    return BadInput(fmt::format(
        "--bounds: found '{}'; expected COORD=LO:HI in degrees, e.g. left_hip_abduction=-30:0",
        item));
  };
  if (eq == std::string::npos || colon == std::string::npos || eq == 0) throw bad();
  double lo = 0, hi = 0;
  try {
    size_t used_lo = 0, used_hi = 0;
    const std::string a = item.substr(eq + 1, colon - eq - 1), b = item.substr(colon + 1);
    lo = std::stod(a, &used_lo);
    hi = std::stod(b, &used_hi);
    if (used_lo != a.size() || used_hi != b.size()) throw bad();
  } catch (const std::logic_error&) {
    throw bad();
  }
  return {item.substr(0, eq), {lo * kRadiansPerDegree, hi * kRadiansPerDegree}};
}

// The target from --code or --somersaults/--twists (the twists only for fixed-n objectives).
design::Target TargetOf(const OptimiseArgs& a, bool fixed_twists) {
  design::Target t;
  t.flight_time = a.flight_time;
  if (!a.code.empty()) {
    if (!std::isnan(a.somersaults) || a.twists != -1)
      throw BadInput(
          "--code gives the somersaults and twists: leave out --somersaults and --twists");
    const design::DiveCode d = ParseCode(a.code, a.direction);
    if (d.position == design::Position::kPike || d.position == design::Position::kTuck)
      throw BadInput(fmt::format(
          "{} ({}): the optimiser designs in the layout shape; piked and tucked codes are not "
          "designable yet (docs/design.md)",
          d.text, d.Describe()));
    t.somersaults = d.somersaults();
    t.twists = d.half_twists / 2;
    // an odd number of half twists is kept with --maximise twists too: the optimiser refuses it
    // with the designer's numbers (exit 2) rather than search whole twists unasked
    t.plus_half_twist = d.half_twists % 2 == 1;
    t.direction = d.SomersaultSign() < 0 ? design::SomersaultDirection::kBackward
                                         : design::SomersaultDirection::kForward;
    if (fixed_twists && t.twists < 1 && !t.plus_half_twist)
      throw BadInput(fmt::format("{} ({}) has no twist to optimise", d.text, d.Describe()));
    return t;
  }
  if (!a.direction.empty())
    throw BadInput("--direction goes with a FIG --code (it overrides the code's direction)");
  if (std::isnan(a.somersaults)) throw BadInput("give --code CODE or --somersaults M");
  t.somersaults = a.somersaults;
  if (fixed_twists && a.twists == -1)
    throw BadInput("--minimise and --robust optimise at a fixed number of twists: give --twists N");
  if (!fixed_twists && a.twists != -1)
    throw BadInput("--maximise twists searches the twists: leave out --twists");
  t.twists = fixed_twists ? a.twists : 0;
  return t;
}

nlohmann::json ParametersJson(const std::vector<design::OptimiseParameter>& ps) {
  nlohmann::json j = nlohmann::json::array();
  for (const design::OptimiseParameter& p : ps) {
    const bool angle = std::string(p.unit) == "rad";
    const double k = angle ? 1 / kRadiansPerDegree : 1;
    j.push_back({{"name", p.name},
                 {"value", p.value * k},
                 {"lo", p.lo * k},
                 {"hi", p.hi * k},
                 {"unit", angle ? "deg" : p.unit}});
  }
  return j;
}

// The command that makes the same file again (without --out, --history, --threads and
// the output switches), for the file's header.
std::string CommandOf(const OptimiseArgs& a) {
  const design::OptimiseOptions defaults, &o = a.options;
  std::string c = "salto optimise --body " + a.body;
  if (!a.code.empty())
    c += " --code " + a.code + (a.direction.empty() ? "" : " --direction " + a.direction);
  else
    c += fmt::format(" --somersaults {}", a.somersaults) +
         (a.twists != -1 ? fmt::format(" --twists {}", a.twists) : std::string());
  c += fmt::format(" --flight-time {}", a.flight_time);
  if (!a.maximise.empty()) c += " --maximise " + a.maximise;
  if (!a.minimise.empty()) c += " --minimise " + a.minimise;
  if (a.robust_ms > 0) c += fmt::format(" --robust {}", a.robust_ms);
  c += " --free";
  for (const std::string& f : a.free) c += " " + f;
  for (const std::string& b : a.bounds) c += " --bounds " + b;
  if (o.robust_samples != defaults.robust_samples)
    c += fmt::format(" --samples {}", o.robust_samples);
  if (o.min_move_time != defaults.min_move_time)
    c += fmt::format(" --min-move-time {}", o.min_move_time);
  if (o.max_move_time != defaults.max_move_time)
    c += fmt::format(" --max-move-time {}", o.max_move_time);
  if (a.move_timing != "shared") c += " --move-timing " + a.move_timing;
  if (o.global_points != defaults.global_points)
    c += fmt::format(" --global-points {}", o.global_points);
  if (o.local_starts != defaults.local_starts)
    c += fmt::format(" --local-starts {}", o.local_starts);
  if (o.local_evaluations != defaults.local_evaluations)
    c += fmt::format(" --local-evaluations {}", o.local_evaluations);
  if (o.seed != defaults.seed) c += fmt::format(" --seed {}", o.seed);
  return c + NameOption(a.name);
}

std::string HistoryCsv(const design::OptimiseResult& r) {
  std::string csv = "evaluation,stage,twists,local,run,feasible,objective,best\n";
  int i = 0;
  for (const design::OptimiseEvaluation& e : r.history)
    csv += fmt::format("{},{},{},{},{},{},{},{}\n", i++, e.stage, e.twists, e.local ? 1 : 0, e.run,
                       e.feasible ? 1 : 0, e.objective, e.best);
  return csv;
}

int RunOptimise(const OptimiseArgs& a) {
  if (a.maximise.empty() == a.minimise.empty() && !(a.maximise.empty() && a.robust_ms > 0))
    throw BadInput(
        "give one of --maximise twists, --minimise tilt|momentum|effort, or --robust SIGMA_MS "
        "alone (the expected entry error at fixed twists)");
  design::OptimiseOptions o = a.options;
  o.objective = !a.maximise.empty()   ? design::Objective::kTwists
                : !a.minimise.empty() ? design::ObjectiveNamed(a.minimise).value()
                                      : design::Objective::kEntryError;
  if (!a.minimise.empty() && a.robust_ms > 0)
    throw BadInput(
        "--robust optimises the expected entry error: use it alone (fixed twists) or with "
        "--maximise twists, not with --minimise");
  if (!(std::isfinite(a.flight_time) && a.flight_time > 0 && a.flight_time <= 100))
    throw BadInput(fmt::format("--flight-time: found {}; expected a flight time in (0, 100] s",
                               a.flight_time));
  o.target = TargetOf(a, o.objective != design::Objective::kTwists);
  o.robust_sigma = a.robust_ms * 1e-3;
  o.move_timing = design::MoveTimingNamed(a.move_timing).value();
  o.free = a.free;
  for (const std::string& b : a.bounds) o.bounds.push_back(ParseBounds(b));

  const DesignBody body =
      LoadDesignBody(a.body, design::BodyPosition::kStraight, design::Technique{}.move_time);
  const design::Technique base =
      TechniqueOn(body, {}, design::Technique{}.move_time, Profile::kCosine);
  std::string why;
  if (!o.IsValid(*body.model, base, &why)) throw BadInput(why);

  const auto t0 = std::chrono::steady_clock::now();
  std::optional<design::OptimiseResult> optimised;
  try {
    ProgressBar bar("optimise", !a.no_progress && !a.json);
    optimised.emplace(design::Optimise(*body.model, base, o, {a.threads, bar.Callback()}));
  } catch (const design::DesignError& e) {
    if (e.kind() == design::DesignError::Kind::kNoConvergence) {
      std::cerr << "salto: " << design::Describe(e) << "\n";
      return kFailure;
    }
    if (o.target.plus_half_twist && !a.code.empty())
      throw BadInput(a.code + ": " + design::Describe(e));
    throw BadInput(design::Describe(e));
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  design::OptimiseResult& r = *optimised;
  design::Design& d = r.design;
  const int n = d.target.twists;
  const double m = d.target.somersaults;
  d.dive.name = a.name.empty() ? fmt::format("{} somersaults, {} twists (optimised: {})", m, n,
                                             design::ObjectiveName(o.objective))
                               : a.name;

  std::string technique;
  for (const design::ShapeChange& c : r.technique.changes)
    if (c.from != c.to || r.technique.start.empty())
      technique += fmt::format("{}{} {:.3f} -> {:.3f} deg", technique.empty() ? "" : ", ",
                               c.coordinate, c.from / kRadiansPerDegree, c.to / kRadiansPerDegree);
  for (const design::ActionMove& m : r.technique.start) {
    double from = 0;
    for (const design::ShapeChange& c : r.technique.changes)
      if (c.coordinate == m.coordinate) from = c.from;
    technique += fmt::format("{}{} {:.3f} -> {:.3f} deg at {:.6f} s for {:.6f} s",
                             technique.empty() ? "" : ", ", m.coordinate, from / kRadiansPerDegree,
                             m.to / kRadiansPerDegree, m.at, m.duration);
  }
  const design::Timings& t = d.timings;
  const std::string header = fmt::format(
      "# Optimised by `{}` (docs/optimise.md): {} {}, {} evaluations.\n"
      "# {} somersaults{} with {} twist{} in {} s; moves{}: {}.\n"
      "# l = {:.9f} kg m^2/s; tau1 = {:.9f}, tau2 = {:.9f}, tau3 = {:.9f}, tau4 = {:.9f}, "
      "tau5 = {:.9f} s.\n"
      "# Checked with salto simulate: somersault error {:.2e} rad, twist error {:.2e} rad, off "
      "the somersault axis {:.2e} rad.\n",
      CommandOf(a), o.objective == design::Objective::kTwists ? "maximise" : "minimise",
      design::ObjectiveName(o.objective), r.evaluations, m,
      d.target.direction == design::SomersaultDirection::kBackward ? " backward" : "", n,
      n == 1 ? "" : "s", d.target.flight_time,
      o.move_timing == design::MoveTiming::kShared
          ? fmt::format(" of {:.6f} s", r.technique.move_time)
          : std::string(),
      technique, d.l, t.tau1, t.tau2, t.tau3, t.tau4, t.tau5, d.somersault_error, d.twist_error,
      d.off_axis);
  namespace fs = std::filesystem;
  const std::string relative_body =
      body.body_file.empty()
          ? ""
          : fs::relative(fs::absolute(body.body_file), fs::absolute(a.out).parent_path()).string();
  std::vector<std::pair<std::string, std::string>> files{
      {a.out, header + io::CanonicalDiveYaml(d.dive, relative_body)}};
  if (!a.history.empty()) files.push_back({a.history, HistoryCsv(r)});
  WriteAllOrNothing(files);

  if (a.json) {
    nlohmann::json j = {
        {"twists", n},
        {"somersaults", m},
        {"flight_time", d.target.flight_time},
        {"objective_name", design::ObjectiveName(o.objective)},
        {"objective", r.value},
        {"evaluations", r.evaluations},
        {"seconds", seconds},
        {"l", d.l},
        {"timings", {t.tau1, t.tau2, t.tau3, t.tau4, t.tau5}},
        {"parameters", ParametersJson(r.parameters)},
        {"check",
         {{"somersault_error", d.somersault_error},
          {"twist_error", d.twist_error},
          {"off_axis", d.off_axis},
          {"max_tilt", d.check.max_tilt}}},
        {"file", a.out},
    };
    if (!r.twists_steps.empty()) {
      nlohmann::json steps = nlohmann::json::array();
      for (const design::TwistsStep& s : r.twists_steps)
        steps.push_back({{"twists", s.twists},
                         {"min_flight", std::isfinite(s.min_flight) ? nlohmann::json(s.min_flight)
                                                                    : nlohmann::json(nullptr)},
                         {"lands", s.lands},
                         {"designed", s.designed}});
      j["twists_tried"] = steps;
    }
    if (r.timing_errors)
      j["entry_error"] = {{"sigma_ms", a.robust_ms},
                          {"samples", r.timing_errors->samples.size()},
                          {"mean", r.timing_errors->mean},
                          {"rms", r.timing_errors->rms},
                          {"max", r.timing_errors->max}};
    std::cout << j.dump(2) << "\n";
    return kSuccess;
  }
  if (a.quiet) return kSuccess;
  std::cout << fmt::format(
      "optimised dive: {} somersaults, {} twist{}, flight {} s ({} {}: {:.9g})\n", m, n,
      n == 1 ? "" : "s", d.target.flight_time,
      o.objective == design::Objective::kTwists ? "maximise" : "minimise",
      design::ObjectiveName(o.objective), r.value);
  for (const design::TwistsStep& s : r.twists_steps)
    std::cout << fmt::format(
        "  {} twist{:<2}          shortest flight found {}{}\n", s.twists, s.twists == 1 ? "" : "s",
        std::isfinite(s.min_flight) ? fmt::format("{:.4f} s", s.min_flight) : std::string("none"),
        s.lands && !s.designed ? " (no landing technique designed at the flight time)" : "");
  for (const design::OptimiseParameter& p : r.parameters) {
    const bool angle = std::string(p.unit) == "rad";
    const double k = angle ? 1 / kRadiansPerDegree : 1;
    std::cout << fmt::format("  {:<34} {:.6f} {} (range {:g} .. {:g})\n", p.name, p.value * k,
                             angle ? "deg" : p.unit, p.lo * k, p.hi * k);
  }
  std::cout << fmt::format(
      "  angular momentum   l = {:.9f} kg m^2/s\n"
      "  timings            tau1..tau5 = {:.6f}, {:.6f}, {:.6f}, {:.6f}, {:.6f} s\n"
      "  check              somersault error {:.2e} rad, twist error {:.2e} rad, off axis "
      "{:.2e} rad\n",
      d.l, t.tau1, t.tau2, t.tau3, t.tau4, t.tau5, d.somersault_error, d.twist_error, d.off_axis);
  if (r.timing_errors)
    std::cout << fmt::format(
        "  entry error        mean {:.4f} rad, rms {:.4f} rad, max {:.4f} rad ({} samples of "
        "{} ms timing errors)\n",
        r.timing_errors->mean, r.timing_errors->rms, r.timing_errors->max,
        r.timing_errors->samples.size(), a.robust_ms);
  std::cout << fmt::format("  {} evaluations in {:.2f} s\n  wrote              {}\n", r.evaluations,
                           seconds, a.out);
  return kSuccess;
}

}  // namespace

void RegisterOptimise(CLI::App& app, std::vector<Command>* commands) {
  auto args = std::make_shared<OptimiseArgs>();
  design::OptimiseOptions& o = args->options;
  CLI::App* cmd = app.add_subcommand(
      "optimise", "optimise the technique of a twisting somersault (docs/optimise.md)");
  cmd->add_option("--body", args->body,
                  "one_arm_diver, human, or a file whose body is used (a dive file: its take-off "
                  "angles are the base technique)")
      ->required();
  cmd->add_option("--somersaults", args->somersaults, "m, somersaults (turns, > 0)");
  cmd->add_option("--twists", args->twists,
                  "n, whole twists, for --minimise and --robust (--maximise searches them)");
  cmd->add_option("--code", args->code,
                  "a World Aquatics dive number or FIG code instead of --somersaults (and "
                  "--twists): docs/dive-codes.md");
  cmd->add_option("--direction", args->direction, "forward or back: the direction of a FIG --code")
      ->check(CLI::IsMember({"forward", "back"}));
  cmd->add_option("--flight-time", args->flight_time, "T_air, s")->required();
  cmd->add_option("--maximise", args->maximise, "twists: the most twists that land")
      ->check(CLI::IsMember({"twists"}));
  cmd->add_option("--minimise", args->minimise,
                  "tilt (largest tilt), momentum (take-off l) or effort (int of the squared "
                  "joint rates), at fixed twists")
      ->check(CLI::IsMember({"tilt", "momentum", "effort"}));
  cmd->add_option("--free", args->free, "the coordinates the optimiser moves (one or more)")
      ->required()
      ->expected(1, -1);
  cmd->add_option("--bounds", args->bounds,
                  "a free coordinate's range COORD=LO:HI in degrees instead of its default "
                  "(repeat for more)");
  cmd->add_option("--robust", args->robust_ms,
                  "SIGMA_MS: minimise the expected entry error under normal timing errors of "
                  "this standard deviation (ms) in each move's start and end")
      ->check(NumberIn(0, 200));
  cmd->add_option("--samples", o.robust_samples,
                  fmt::format("Monte Carlo samples per candidate with --robust (default {})",
                              o.robust_samples))
      ->transform(WholeNumberIn(1, 10000));
  cmd->add_option("--min-move-time", o.min_move_time,
                  fmt::format("shortest move, s (default {:g})", o.min_move_time))
      ->check(NumberIn(1e-3, 2));
  cmd->add_option("--max-move-time", o.max_move_time,
                  fmt::format("longest move, s (default {:g})", o.max_move_time))
      ->check(NumberIn(1e-3, 2));
  cmd->add_option("--move-timing", args->move_timing,
                  "shared: one move time for all free coordinates (default); each: every free "
                  "coordinate's move has its own start and duration (docs/optimise.md)")
      ->check(CLI::IsMember({"shared", "each"}));
  cmd->add_option("--global-points", o.global_points,
                  "points of the global stage (default 8 (d + 1) for d parameters)")
      ->transform(WholeNumberIn(0, 100000));
  cmd->add_option(
         "--local-starts", o.local_starts,
         fmt::format("local runs from the best global points (default {})", o.local_starts))
      ->transform(WholeNumberIn(0, 100));
  cmd->add_option("--local-evaluations", o.local_evaluations,
                  fmt::format("evaluations per local run (default {})", o.local_evaluations))
      ->transform(WholeNumberIn(1, 100000));
  cmd->add_option("--seed", o.seed, "seed of the global points and the Monte Carlo (default 1)");
  cmd->add_option("--threads", args->threads,
                  "worker threads, 0 = one per core (default); the result does not depend on it")
      ->transform(WholeNumberIn(0, 1024));
  cmd->add_flag("--no-progress", args->no_progress,
                "no progress bar (it is drawn only when standard error is a terminal)");
  cmd->add_option("--out", args->out, "write the optimised dive file here")->required();
  cmd->add_option("--history", args->history,
                  "write every evaluation as CSV here (the convergence history)");
  cmd->add_option("--name", args->name, "name of the dive in the file");
  cmd->add_flag("--json", args->json, "print the result as JSON on standard output");
  cmd->add_flag("--quiet,-q", args->quiet, "print nothing on success");
  commands->push_back({cmd, [args] { return RunOptimise(*args); }});
}

}  // namespace salto::cli
