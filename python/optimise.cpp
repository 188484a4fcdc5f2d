// The technique optimiser in Python (design/optimise.hpp): what `salto optimise` computes, with
// the same messages (salto.DesignError).
#include "salto/design/optimise.hpp"

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>

#include "common.hpp"
#include "design_common.hpp"

namespace salto::python {
namespace {

py::dict OptimiseDict(design::OptimiseResult& r) {
  py::dict out;
  design::Design& d = r.design;
  out["objective"] = design::ObjectiveName(r.objective);
  out["value"] = r.value;
  out["twists"] = d.target.twists;
  out["somersaults"] = d.target.somersaults;
  out["flight_time"] = d.target.flight_time;
  out["l"] = d.l;
  out["timings"] = TimingsDict(d.timings);
  out["split"] = r.split;
  out["evaluations"] = r.evaluations;
  py::list parameters;
  for (const design::OptimiseParameter& p : r.parameters) {
    py::dict q;
    q["name"] = p.name;
    q["value"] = p.value;
    q["lo"] = p.lo;
    q["hi"] = p.hi;
    q["unit"] = p.unit;
    parameters.append(q);
  }
  out["parameters"] = parameters;
  // (coordinate, from, to) of each coordinate: its own move's end where it moves on its own
  py::list moves;
  for (const design::ShapeChange& c : r.technique.changes) {
    double to = c.to;
    for (const design::ActionMove& m : r.technique.start)
      if (m.coordinate == c.coordinate) to = m.to;
    moves.append(py::make_tuple(c.coordinate, c.from, to));
  }
  out["technique"] = moves;
  out["move_time"] = r.technique.move_time;
  // the history as columns
  const size_t n = r.history.size();
  py::array_t<int> twists(static_cast<py::ssize_t>(n)), run(static_cast<py::ssize_t>(n));
  py::array_t<bool> local(static_cast<py::ssize_t>(n)), feasible(static_cast<py::ssize_t>(n));
  std::vector<double> objective(n), best(n);
  py::list stage;
  const size_t width = r.parameters.size();
  for (size_t i = 0; i < n; ++i) {
    const design::OptimiseEvaluation& e = r.history[i];
    stage.append(e.stage);
    twists.mutable_data()[i] = e.twists;
    run.mutable_data()[i] = e.run;
    local.mutable_data()[i] = e.local;
    feasible.mutable_data()[i] = e.feasible;
    objective[i] = e.objective;
    best[i] = e.best;
  }
  py::dict history;
  history["stage"] = stage;
  history["twists"] = twists;
  history["local"] = local;
  history["run"] = run;
  history["feasible"] = feasible;
  history["objective"] = Array(objective);
  history["best"] = Array(best);
  // x has the final layout's width only in the final stage: pad the others with NaN
  history["x"] = Rows(n, width, [&](size_t i, size_t j) {
    const auto& x = r.history[i].x;
    return j < x.size() ? x[j] : std::nan("");
  });
  out["history"] = history;
  py::list steps;
  for (const design::TwistsStep& s : r.twists_steps) {
    py::dict q;
    q["twists"] = s.twists;
    q["min_flight"] = s.min_flight;
    q["lands"] = s.lands;
    q["designed"] = s.designed;
    steps.append(q);
  }
  out["twists_tried"] = steps;
  if (r.timing_errors) {
    py::dict e;
    e["mean"] = r.timing_errors->mean;
    e["rms"] = r.timing_errors->rms;
    e["max"] = r.timing_errors->max;
    e["samples"] = static_cast<int>(r.timing_errors->samples.size());
    out["entry_error"] = e;
  } else {
    out["entry_error"] = py::none();
  }
  out["check"] = ResultDict(d.dive, d.check);
  out["somersault_error"] = d.somersault_error;
  out["twist_error"] = d.twist_error;
  out["off_axis"] = d.off_axis;
  out["dive"] = py::cast(std::move(d.dive));
  return out;
}

}  // namespace

void RegisterOptimise(py::module_& m) {
  {
    const design::OptimiseOptions o;
    py::dict defaults;
    defaults["flight_time"] = o.target.flight_time;
    defaults["somersaults"] = o.target.somersaults;
    defaults["min_move_time"] = o.min_move_time;
    defaults["max_move_time"] = o.max_move_time;
    defaults["move_timing"] = design::MoveTimingName(o.move_timing);
    defaults["samples"] = o.robust_samples;
    defaults["seed"] = o.seed;
    defaults["global_points"] = o.global_points;
    defaults["local_starts"] = o.local_starts;
    defaults["local_evaluations"] = o.local_evaluations;
    defaults["threads"] = ParallelOptions{}.threads;
    py::dict all = m.attr("_DEFAULTS");
    all["optimise"] = defaults;
  }
  m.def(
      "_optimise",
      [](const py::object& body_arg, double somersaults, int twists, double flight_time,
         const std::string& objective, const std::vector<std::string>& free,
         const std::vector<std::tuple<std::string, double, double>>& bounds, double robust_ms,
         int robust_samples, double min_move_time, double max_move_time, int global_points,
         int local_starts, int local_evaluations, std::uint64_t seed, bool backward, int threads,
         py::object progress, const std::string& move_timing, const std::string& code,
         const std::string& direction) {
        if (threads < 0) throw py::value_error("threads must be >= 0 (0: one per core)");
        const ResolvedBody body = ResolveBody(body_arg);
        // the preset's technique, or the dive's take-off angles held: the free coordinates move
        const design::Technique base =
            MakeTechnique(body, py::list(), design::Technique{}.move_time, Profile::kCosine,
                          /*moves_optional=*/true);
        design::OptimiseOptions o;
        const std::optional<design::Objective> named = design::ObjectiveNamed(objective);
        if (!named)
          throw py::value_error("objective: found '" + objective +
                                "'; expected twists, tilt, momentum, effort or entry_error");
        o.objective = *named;
        o.target.somersaults = somersaults;
        o.target.twists = twists;
        o.target.flight_time = flight_time;
        o.target.direction = backward ? design::SomersaultDirection::kBackward
                                      : design::SomersaultDirection::kForward;
        // a code sets somersaults, twists and direction, as `salto optimise --code`
        if (!code.empty()) {
          const design::DiveCode d = ParseCodeArg(code, direction);
          if (d.position == design::Position::kPike || d.position == design::Position::kTuck)
            throw py::value_error(fmt::format(
                "{} ({}): the optimiser designs in the layout shape; piked and tucked codes are "
                "not designable yet (docs/design.md)",
                d.text, d.Describe()));
          o.target.somersaults = d.somersaults();
          o.target.twists = d.half_twists / 2;
          // kept with objective "twists" too: the optimiser refuses it with the designer's
          // numbers rather than search whole twists unasked
          o.target.plus_half_twist = d.half_twists % 2 == 1;
          o.target.direction = d.SomersaultSign() < 0 ? design::SomersaultDirection::kBackward
                                                      : design::SomersaultDirection::kForward;
          if (o.objective != design::Objective::kTwists && o.target.twists < 1 &&
              !o.target.plus_half_twist)
            throw py::value_error(
                fmt::format("{} ({}) has no twist to optimise", d.text, d.Describe()));
        }
        o.free = free;
        for (const auto& [c, lo, hi] : bounds) o.bounds.push_back({c, {lo, hi}});
        o.robust_sigma = robust_ms * 1e-3;
        o.robust_samples = robust_samples;
        const std::optional<design::MoveTiming> timing = design::MoveTimingNamed(move_timing);
        if (!timing)
          throw py::value_error("move_timing: found '" + move_timing +
                                "'; expected shared or each");
        o.move_timing = *timing;
        o.min_move_time = min_move_time;
        o.max_move_time = max_move_time;
        o.global_points = global_points;
        o.local_starts = local_starts;
        o.local_evaluations = local_evaluations;
        o.seed = seed;
        Progress report(std::move(progress));
        std::optional<design::OptimiseResult> r;
        try {
          py::gil_scoped_release release;
          r.emplace(design::Optimise(*body.model, base, o, {threads, report.Fn()}));
        } catch (const design::DesignError& e) {
          // as the command line: an odd number of half twists names the code it came from
          if (o.target.plus_half_twist && !code.empty()) RaiseDesignError(e, code + ": ");
          throw;
        }
        return OptimiseDict(*r);
      },
      py::arg("body"), py::arg("somersaults"), py::arg("twists"), py::arg("flight_time"),
      py::arg("objective"), py::arg("free"), py::arg("bounds"), py::arg("robust_ms"),
      py::arg("robust_samples"), py::arg("min_move_time"), py::arg("max_move_time"),
      py::arg("global_points"), py::arg("local_starts"), py::arg("local_evaluations"),
      py::arg("seed"), py::arg("backward"), py::arg("threads"), py::arg("progress"),
      py::arg("move_timing"), py::arg("code"), py::arg("direction"));
}

}  // namespace salto::python
