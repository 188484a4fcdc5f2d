// salto_perf_set: times every dive of the benchmark set (bench/dive_set.hpp) at the default
// options and prints one JSON object per line and dive (docs/performance.md,
// scripts/performance.py):
//
//   build/bench/salto_perf_set [--trees N] [--humans N] [--repeat N] [--kind NAME] [--seed S]
//                              [--rtol R] [--write DIR]
//
// (R: the timed runs' tolerance, by default SimulateOptions' own; --write DIR writes the chosen
// dives as dive files DIR/KIND_SEED.yaml instead of timing them, for `salto bench` and
// salto_simbody_bench)
// label, kind, seed, segments, coordinates, moving_coordinates, moves, duration (s),
// us_per_dive_min (the fastest of the timed runs, as `salto bench`'s us_per_dive_min) and
// us_per_dive_median, rhs_evaluations, steps, rejected_steps, stages (the intervals between
// breakpoints of the motion) and closed_form_intervals, us_per_segment and
// ns_per_rhs_evaluation (from the fastest run), error (rad: the final orientation against a
// reference run with rkf78 at rtol 1e-14), somersaults and twists; a sampled dive adds
// sampled_vs_formula (rad), the angle between its reference's final orientation and that of the
// same dive with the formula motion. One thread; the clock is read here, between whole
// simulations.
#include <algorithm>
#include <chrono>
#include <fstream>
#include <cstdlib>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "dive_set.hpp"
#include "salto/io/dive_file.hpp"
#include "salto/simulate.hpp"

namespace {

using salto::bench::DiveKind;
using salto::bench::DiveRecipe;

// the reference run, as `salto bench` makes it
constexpr double kReferenceRtol = 1e-14;

struct Args {
  salto::bench::DiveSetOptions set;
  int repeat = 40;
  std::optional<std::string> kind;              // only dives of this kind
  std::optional<std::uint64_t> seed;            // only dives of this seed
  double rtol = salto::SimulateOptions{}.rtol;  // of the timed runs
  std::optional<std::string> write;             // a folder to write the dives to
};

[[noreturn]] void Usage(const std::string& why) {
  std::cerr << "salto_perf_set: " << why
            << "\nusage: salto_perf_set [--trees N] [--humans N] [--repeat N] [--kind "
               "tree|human|human_sampled] [--seed S] [--rtol R] [--write DIR]\n";
  std::exit(2);
}

Args Parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) Usage(flag + " needs a value");
    const std::string value = argv[++i];
    char* end = nullptr;
    const long number = std::strtol(value.c_str(), &end, 10);
    const bool whole = *end == '\0' && number >= 0;
    if (flag == "--kind") {
      a.kind = value;
    } else if (flag == "--write") {
      a.write = value;
    } else if (flag == "--rtol") {
      a.rtol = std::strtod(value.c_str(), &end);
      if (*end != '\0' || !(a.rtol > 0)) Usage("--rtol: not a positive number: " + value);
    } else if (!whole) {
      Usage(flag + ": not a whole number: " + value);
    } else if (flag == "--trees") {
      a.set.trees = static_cast<int>(number);
    } else if (flag == "--humans") {
      a.set.humans = static_cast<int>(number);
    } else if (flag == "--repeat") {
      a.repeat = std::max(1, static_cast<int>(number));
    } else if (flag == "--seed") {
      a.seed = static_cast<std::uint64_t>(number);
    } else {
      Usage("unknown option " + flag);
    }
  }
  return a;
}

double Median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  const size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = Parse(argc, argv);
  salto::SimulateOptions defaults;
  defaults.rtol = args.rtol;
  salto::SimulateOptions tight;
  tight.rtol = kReferenceRtol;
  tight.integrator = salto::Integrator::kRungeKuttaFehlberg78;
  // the formula dives' reference orientations, for their sampled twins (which follow them)
  std::map<std::uint64_t, Eigen::Quaterniond> formula_reference;

  for (const DiveRecipe& recipe : salto::bench::DiveSet(args.set)) {
    const salto::bench::DiveLabel& label = recipe.label;
    const bool wanted = !args.kind || *args.kind == salto::bench::KindName(label.kind);
    // a formula dive gives its sampled twin the comparison even when only the twins are timed
    const bool twin_needs_it = label.kind == DiveKind::kHuman && args.kind == "human_sampled";
    if ((!wanted && !twin_needs_it) || (args.seed && *args.seed != label.seed)) continue;
    const salto::Dive dive = recipe.Build();
    if (args.write) {
      if (!wanted) continue;
      const std::string path = *args.write + "/" + salto::bench::KindName(label.kind) + "_" +
                               std::to_string(label.seed) + ".yaml";
      std::ofstream out(path);
      out << "# salto_perf_set --kind " << salto::bench::KindName(label.kind) << " --seed "
          << label.seed << ": " << label.Name() << " (bench/dive_set.hpp)\n"
          << salto::io::CanonicalDiveYaml(dive);
      if (!out) {
        std::cerr << "salto_perf_set: cannot write " << path << "\n";
        return 1;
      }
      std::cout << path << std::endl;
      continue;
    }
    const salto::SimulationResult reference = salto::Simulate(dive, tight);
    if (label.kind == DiveKind::kHuman) formula_reference[label.seed] = reference.q_WB;
    if (!wanted) continue;
    // one untimed run warms the caches and gives the numbers every run repeats
    const salto::SimulationResult r = salto::Simulate(dive, defaults);
    std::vector<double> us(args.repeat);
    for (double& t : us) {
      const auto start = std::chrono::steady_clock::now();
      const salto::SimulationResult again = salto::Simulate(dive, defaults);
      const auto end = std::chrono::steady_clock::now();
      t = std::chrono::duration<double, std::micro>(end - start).count();
      if (again.diagnostics.rhs_evaluations != r.diagnostics.rhs_evaluations) {
        std::cerr << "salto_perf_set: " << label.Name()
                  << ": a repeated simulation took a different number of evaluations\n";
        return 1;
      }
    }
    const double fastest = *std::min_element(us.begin(), us.end());
    const long evaluations = r.diagnostics.rhs_evaluations;
    nlohmann::json line = {
        {"label", label.Name()},
        {"kind", salto::bench::KindName(label.kind)},
        {"seed", label.seed},
        {"segments", label.segments},
        {"coordinates", dive.body.num_coordinates()},
        {"moving_coordinates", label.moving_coordinates},
        {"moves", label.moves},
        {"duration", dive.duration},
        {"repeat", args.repeat},
        {"us_per_dive_min", fastest},
        {"us_per_dive_median", Median(us)},
        {"rhs_evaluations", evaluations},
        {"steps", r.diagnostics.steps},
        {"rejected_steps", r.diagnostics.rejected_steps},
        {"stages", r.intervals.size()},
        {"closed_form_intervals", r.diagnostics.closed_form_intervals},
        {"us_per_segment", fastest / label.segments},
        {"ns_per_rhs_evaluation", 1e3 * fastest / static_cast<double>(evaluations)},
        {"error", r.q_WB.angularDistance(reference.q_WB)},
        {"somersaults", r.somersaults()},
        {"twists", r.twists()}};
    if (label.kind == DiveKind::kHumanSampled && formula_reference.count(label.seed))
      line["sampled_vs_formula"] = reference.q_WB.angularDistance(formula_reference[label.seed]);
    std::cout << line.dump() << std::endl;
  }
  return 0;
}
