// salto design and salto scan: the dive designer and the flight-time scan
// (include/salto/design/, docs/design.md).
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>

#include "command.hpp"
#include "design_inputs.hpp"
#include "progress.hpp"
#include "salto/design/code_design.hpp"
#include "salto/design/designer.hpp"
#include "salto/design/dive_code.hpp"
#include "salto/design/scan.hpp"
#include "salto/design/technique_search.hpp"
#include "salto/io/dive_file.hpp"
#include "salto/units.hpp"

namespace salto::cli {
namespace {

// the names --profile and --return accept, from the library's tables
std::vector<std::string> ProfileNameList() {
  std::vector<std::string> names;
  for (const ProfileInfo& p : Profiles()) names.push_back(p.name);
  return names;
}
std::vector<std::string> ReturnTimingNameList() {
  std::vector<std::string> names;
  for (const design::ReturnTimingInfo& r : design::ReturnTimings()) names.push_back(r.name);
  return names;
}

// Options both commands share: the body and the technique.
// Defaults from the library's option structs.
struct BodyArgs {
  std::string body = "one_arm_diver";
  std::vector<std::string> moves;        // COORD:FROM_DEG:TO_DEG
  std::vector<std::string> start, stop;  // COORD:TO_DEG:AT_S:DURATION_S
  double contact_tilt = 0;               // deg
  double move_time = design::Technique{}.move_time;
  std::string profile = ProfileName(design::Technique{}.profile);
  std::string return_timing = design::ReturnTimingName(design::DesignOptions{}.return_timing);
  double split = design::DesignOptions{}.split;
  bool no_joint_ranges = false;  // design outside the ranges of motion too
};

void AddBodyOptions(CLI::App* app, BodyArgs* a, bool body_required) {
  auto* body = app->add_option("--body", a->body,
                               "one_arm_diver, human, or a file whose body is used: a dive file, "
                               "a .bioMod model or a Yeadon measurement file (then --move is "
                               "required)");
  if (body_required) body->required();
  app->add_option("--move", a->moves,
                  "the twist-starting move of one coordinate, COORD:FROM_DEG:TO_DEG (repeat for "
                  "more; FROM = TO holds the coordinate)");
  app->add_option("--start", a->start,
                  "one more move of the twist-starting action, COORD:TO_DEG:AT_S:DURATION_S "
                  "(AT_S from the start of the action; repeat for moves in sequence or "
                  "overlapping)");
  app->add_option("--stop", a->stop,
                  "a move of the twist-stopping action, COORD:TO_DEG:AT_S:DURATION_S (repeat); "
                  "without --stop the stop action is the start action mirrored in time");
  app->add_option("--contact-tilt", a->contact_tilt,
                  "contact twist: L_B(0) tilted this many degrees off the somersault axis "
                  "towards the head (default 0)");
  app->add_option("--move-time", a->move_time,
                  fmt::format("duration of each move, s (default {:g})", a->move_time));
  app->add_option("--profile", a->profile, "time profile of the moves: cosine, quintic, linear")
      ->check(CLI::IsMember(ProfileNameList()));
  app->add_option("--return", a->return_timing,
                  "timing of the move back: auto, mirror (tau4 = tau2) or adjust (tau4 solved)")
      ->check(CLI::IsMember(ReturnTimingNameList()));
  app->add_flag("--no-joint-ranges", a->no_joint_ranges,
                "design even when the technique leaves a coordinate's range of motion (by "
                "default such a technique exits 2 with the angle and the range)");
  app->add_option(
      "--split", a->split,
      fmt::format("share of the pure somersault done before the twist, 0..1 (default {:g})",
                  a->split));
}

double ParseNumber(const std::string& text, const std::string& item) {
  double x = 0;
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, x);
  if (text.empty() || ec != std::errc() || p != end || !std::isfinite(x))
    throw BadInput(
        fmt::format("--move: found '{}' in '{}'; expected an angle in degrees", text, item));
  return x;
}

design::ShapeChange ParseMove(const std::string& item) {
  const size_t a = item.find(':'), b = a == std::string::npos ? a : item.find(':', a + 1);
  if (a == std::string::npos || b == std::string::npos ||
      item.find(':', b + 1) != std::string::npos || a == 0)
    throw BadInput(fmt::format(
        "--move: found '{}'; expected COORD:FROM_DEG:TO_DEG, e.g. right_arm_abduction:180:0",
        item));
  return {item.substr(0, a), ParseNumber(item.substr(a + 1, b - a - 1), item) * kRadiansPerDegree,
          ParseNumber(item.substr(b + 1), item) * kRadiansPerDegree};
}

// COORD:TO_DEG:AT_S:DURATION_S of --start and --stop, with the moves' profile
design::ActionMove ParseActionMove(const std::string& item, const char* option, Profile profile) {
  std::vector<std::string> parts;
  for (size_t from = 0;;) {
    const size_t colon = item.find(':', from);
    parts.push_back(item.substr(from, colon - from));
    if (colon == std::string::npos) break;
    from = colon + 1;
  }
  if (parts.size() != 4 || parts[0].empty())
    throw BadInput(
        fmt::format("{}: found '{}'; expected COORD:TO_DEG:AT_S:DURATION_S, e.g. "
                    "left_hip_abduction:-20:0.1:0.2",
                    option, item));
  auto number = [&](const std::string& text, const char* what) {
    double x = 0;
    const char* end = text.data() + text.size();
    const auto [p, ec] = std::from_chars(text.data(), end, x);
    if (text.empty() || ec != std::errc() || p != end || !std::isfinite(x))
      throw BadInput(fmt::format("{}: found '{}' in '{}'; expected {}", option, text, item, what));
    return x;
  };
  return {parts[0], number(parts[1], "an angle in degrees") * kRadiansPerDegree,
          number(parts[2], "a start in seconds"), number(parts[3], "a duration in seconds"),
          profile};
}

struct Resolved {
  std::unique_ptr<BodyModel> body;
  design::Technique technique;
  std::string description;  // for the report and the file's comment
  std::string body_file;    // a body file on its own (Yeadon, .bioMod): the design refers to it
};

std::string DescribeTechnique(const design::Technique& t) {
  std::string moving, held;
  for (const auto& c : t.changes) {
    if (c.from != c.to)
      moving += fmt::format("{}{} {:g} -> {:g} deg", moving.empty() ? "" : ", ", c.coordinate,
                            c.from / kRadiansPerDegree, c.to / kRadiansPerDegree);
    else
      held += fmt::format("{}{} {:g} deg", held.empty() ? "" : ", ", c.coordinate,
                          c.from / kRadiansPerDegree);
  }
  std::string more;
  for (const design::ActionMove& m : t.start)
    more += fmt::format("{}{} -> {:g} deg at {:g} s for {:g} s", more.empty() ? "" : ", ",
                        m.coordinate, m.to / kRadiansPerDegree, m.at, m.duration);
  std::string stop;
  for (const design::ActionMove& m : t.stop)
    stop += fmt::format("{}{} -> {:g} deg at {:g} s for {:g} s", stop.empty() ? "" : ", ",
                        m.coordinate, m.to / kRadiansPerDegree, m.at, m.duration);
  std::string text = moving;
  if (!more.empty()) text += (text.empty() ? "" : "; ") + more;
  text += held.empty() ? "" : " (held: " + held + ")";
  if (!stop.empty()) text += "; stop " + stop;
  if (t.contact_tilt != 0)
    text += fmt::format("; contact tilt {:g} deg", t.contact_tilt / kRadiansPerDegree);
  return text;
}

// The body and the technique, for the report and the file's comment.
std::string DescribeResolved(const BodyArgs& a, design::BodyPosition position,
                             const design::Technique& t) {
  const char* shape = position == design::BodyPosition::kPike   ? ", piked"
                      : position == design::BodyPosition::kTuck ? ", tucked"
                                                                : "";
  return fmt::format("{}{}; move {} in {} s ({})", a.body, shape, DescribeTechnique(t), a.move_time,
                     a.profile);
}

// position: the somersault shape a dive code asks for; the human preset's technique holds it
Resolved Resolve(const BodyArgs& a,
                 design::BodyPosition position = design::BodyPosition::kStraight) {
  if (!(std::isfinite(a.move_time) && a.move_time > 0 && a.move_time <= 10))
    throw BadInput(
        fmt::format("--move-time: found {}; expected a duration in (0, 10] s", a.move_time));
  if (!(a.split >= 0 && a.split <= 1))
    throw BadInput(fmt::format("--split: found {}; expected a share in [0, 1]", a.split));
  std::vector<design::ShapeChange> moves;
  for (const std::string& m : a.moves) moves.push_back(ParseMove(m));
  DesignBody body = LoadDesignBody(a.body, position, a.move_time);
  if (body.dive && moves.empty() && a.start.empty() && a.contact_tilt == 0)
    throw BadInput(
        fmt::format("--body {}: a body from a file needs its twist-starting move: give --move "
                    "COORD:FROM_DEG:TO_DEG (or --start, --contact-tilt)",
                    a.body));
  const Profile profile = ProfileNamed(a.profile).value();  // checked by --profile
  Resolved r;
  r.technique = TechniqueOn(body, moves, a.move_time, profile);
  r.body = std::move(body.model);
  r.body_file = body.body_file;
  for (const std::string& m : a.start)
    r.technique.start.push_back(ParseActionMove(m, "--start", profile));
  for (const std::string& m : a.stop)
    r.technique.stop.push_back(ParseActionMove(m, "--stop", profile));
  if (!(std::isfinite(a.contact_tilt) && std::abs(a.contact_tilt) < 90))
    throw BadInput(
        fmt::format("--contact-tilt: found {}; expected degrees in (-90, 90)", a.contact_tilt));
  r.technique.contact_tilt = a.contact_tilt * kRadiansPerDegree;
  std::string why;
  if (!r.technique.IsValid(*r.body, &why)) throw BadInput("--move: " + why);
  r.description = DescribeResolved(a, position, r.technique);
  return r;
}

// The human preset with its own technique (no --move, --start, --stop, --contact-tilt): the
// designer may search among the techniques its coordinates allow.
bool Searchable(const BodyArgs& a) {
  return a.body == "human" && a.moves.empty() && a.start.empty() && a.stop.empty() &&
         a.contact_tilt == 0;
}

design::DesignOptions OptionsOf(const BodyArgs& a) {
  design::DesignOptions o;
  o.split = a.split;
  o.return_timing = design::ReturnTimingNamed(a.return_timing).value();  // checked by --return
  o.within_ranges = !a.no_joint_ranges;
  return o;
}

// No dive exists (or the request is out of range): exit 2 with the reason; a solve that did
// not converge is a failure to compute (exit 1).
int Report(const design::DesignError& e) {
  if (e.kind() == design::DesignError::Kind::kNoConvergence) {
    std::cerr << "salto: " << design::Describe(e) << "\n";
    return kFailure;
  }
  throw BadInput(design::Describe(e));
}

struct DesignArgs {
  BodyArgs body;
  double somersaults = NAN, flight_time = 0;  // NaN: not given
  int twists = -1;                            // -1: not given
  std::string code, direction;
  std::string out, name;
  bool quiet = false;
  bool split_given = false;
};

using CodeTarget = design::CodeRequest;

// Reads --code (and --direction) into a target with flight time T (s), refusing what the
// designer cannot make: the piked and tucked somersault shapes, and FIG codes that twist in more
// than one somersault. split_given: --split was given (a FIG code's twisting somersault sets it).
struct CodeArgs {
  std::string code, direction;
  bool split_given = false;
  double flight_time = 0;
};
CodeTarget TargetOfCode(const CodeArgs& a) {
  const design::DiveCode d = ParseCode(a.code, a.direction);
  if (d.notation == design::Notation::kWorldAquatics && !a.direction.empty())
    throw BadInput(
        fmt::format("--direction: {} is a World Aquatics dive number, which names its "
                    "direction ({}); --direction is for FIG codes",
                    d.text, design::DirectionName(d.direction)));
  try {
    return design::RequestOfCode(d, a.flight_time);
  } catch (const design::DesignError& e) {
    throw BadInput(design::Describe(e));
  }
}

int RunDesign(const DesignArgs& a) {
  const bool by_code = !a.code.empty();
  if (by_code && (!std::isnan(a.somersaults) || a.twists != -1))
    throw BadInput("--code gives the somersaults and twists: leave out --somersaults and --twists");
  if (!by_code && (std::isnan(a.somersaults) || a.twists == -1))
    throw BadInput("give --code CODE, or --somersaults M and --twists N");
  if (!by_code && !a.direction.empty())
    throw BadInput("--direction goes with a FIG --code (it overrides the code's direction)");
  if (!by_code && !(std::isfinite(a.somersaults) && a.somersaults > 0 && a.somersaults <= 20))
    throw BadInput(
        fmt::format("--somersaults: found {}; expected turns in (0, 20]", a.somersaults));
  if (!by_code && (a.twists < 0 || a.twists > 50))
    throw BadInput(fmt::format("--twists: found {}; expected whole twists in 0..50", a.twists));
  if (!(std::isfinite(a.flight_time) && a.flight_time > 0 && a.flight_time <= 100))
    throw BadInput(fmt::format("--flight-time: found {}; expected a flight time in (0, 100] s",
                               a.flight_time));
  std::optional<CodeTarget> coded;
  if (by_code) coded = TargetOfCode({a.code, a.direction, a.split_given, a.flight_time});
  const design::Target target =
      coded ? coded->target : design::Target{a.somersaults, a.twists, a.flight_time};
  const design::BodyPosition position = coded ? coded->position : design::BodyPosition::kStraight;
  Resolved r = Resolve(a.body, position);
  design::DesignOptions options = OptionsOf(a.body);
  if (coded && coded->twisting_somersault > 0 && a.split_given)
    throw BadInput(fmt::format(
        "--split: {} ({}) places the twist in the {} somersault, which sets the split; leave "
        "out --split",
        coded->code.text, coded->code.Describe(), design::Ordinal(coded->twisting_somersault)));
  std::optional<design::Design> designed;
  double split = options.split;
  auto design_one = [&](const design::Technique& t) {
    return coded ? design::DesignCodeDive(*r.body, t, *coded, options, a.split_given, &split)
                 : design::DesignDive(*r.body, t, target, options);
  };
  // the preset's technique, or the first of the body's others that lands
  std::string search;
  try {
    if (Searchable(a.body)) {
      std::vector<design::TechniqueCandidate> candidates =
          design::CandidateTechniques(*r.body, position, a.body.move_time);
      for (design::TechniqueCandidate& c : candidates) c.technique.profile = r.technique.profile;
      design::SearchResult found = design::SearchTechniques(candidates, design_one);
      designed = std::move(found.design);
      const design::TechniqueCandidate& chosen = candidates[found.chosen];
      r.technique = chosen.technique;
      r.description = DescribeResolved(a.body, position, r.technique);
      // said only when the preset's own technique did not land
      if (found.chosen > 0) {
        std::string refused;
        for (const std::string& why : found.refused) refused += "; " + why;
        search = fmt::format(
            "{}, the {} of the {} techniques the body's coordinates allow, tried in order{}",
            chosen.name, design::Ordinal(found.chosen + 1), candidates.size(), refused);
      }
    } else {
      designed.emplace(design_one(r.technique));
    }
  } catch (const design::DesignError& e) {
    return Report(e);
  }
  options.split = split;
  design::Design& d = *designed;
  const bool backward = target.direction == design::SomersaultDirection::kBackward;
  const double m = target.somersaults;
  const int n = target.twists;
  if (coded)
    d.dive.name = fmt::format("{}: {} (designed, {} s)", coded->code.text, coded->code.Describe(),
                              a.flight_time);
  if (!a.name.empty()) d.dive.name = a.name;
  const design::Timings& t = d.timings;
  const std::string stages =
      fmt::format("tau1 = {:.9f}, tau2 = {:.9f}, tau3 = {:.9f}, tau4 = {:.9f}, tau5 = {:.9f} s",
                  t.tau1, t.tau2, t.tau3, t.tau4, t.tau5);
  const std::string check = fmt::format(
      "somersault error {:.2e} rad, twist error {:.2e} rad, off the somersault axis {:.2e} rad",
      d.somersault_error, d.twist_error, d.off_axis);
  // the command that makes this file again (without --out)
  std::string command =
      coded
          ? fmt::format("salto design --body {} --code {}{} --flight-time {}", a.body.body, a.code,
                        a.direction.empty() ? "" : " --direction " + a.direction, a.flight_time)
          : fmt::format("salto design --body {} --somersaults {} --twists {} --flight-time {}",
                        a.body.body, a.somersaults, a.twists, a.flight_time);
  for (const std::string& m : a.body.moves) command += " --move " + m;
  for (const std::string& m : a.body.start) command += " --start " + m;
  for (const std::string& m : a.body.stop) command += " --stop " + m;
  if (a.body.contact_tilt != 0) command += fmt::format(" --contact-tilt {}", a.body.contact_tilt);
  if (a.body.move_time != 0.25) command += fmt::format(" --move-time {}", a.body.move_time);
  if (a.body.profile != "cosine") command += " --profile " + a.body.profile;
  if (a.body.return_timing != "auto") command += " --return " + a.body.return_timing;
  if (a.body.split != 0) command += fmt::format(" --split {}", a.body.split);
  if (a.body.no_joint_ranges) command += " --no-joint-ranges";
  command += NameOption(a.name);
  // for a code: what it means, and where the twist was placed
  std::string placed;
  if (coded && coded->twisting_somersault > 0 && n > 0)
    placed = fmt::format("the twist in the {} somersault (split {:.6g})",
                         design::Ordinal(coded->twisting_somersault), options.split);
  const std::string code_line =
      coded ? fmt::format("# {}: {}{}.\n", coded->code.text, coded->code.Describe(),
                          placed.empty() ? "" : "; " + placed)
            : "";
  const std::string technique_line = search.empty() ? "" : "# Technique: " + search + ".\n";
  const std::string header = fmt::format(
      "# Designed by `{}` (docs/design.md):\n"
      "{}{}"
      "# {} somersaults{} with {} twist{} in {} s of flight; {}.\n"
      "# l = {:.9f} kg m^2/s{}; {}{}.\n"
      "# Checked with salto simulate: {}.\n",
      command, code_line, technique_line, m, backward ? " backward" : "", n, n == 1 ? "" : "s",
      a.flight_time, r.description, d.l, backward ? " (L_B(0) = (0, -l, 0))" : "", stages,
      d.return_adjusted ? " (tau4 adjusted)" : "", check);
  // a body file is named as seen from the written file's folder
  namespace fs = std::filesystem;
  const std::string body_file =
      r.body_file.empty()
          ? ""
          : fs::relative(fs::absolute(r.body_file), fs::absolute(a.out).parent_path()).string();
  WriteWhole(a.out, header + io::CanonicalDiveYaml(d.dive, body_file));
  if (a.quiet) return kSuccess;
  if (coded)
    std::cout << fmt::format("code               {}: {}{}\n", coded->code.text,
                             coded->code.Describe(), placed.empty() ? "" : "; " + placed);
  if (!search.empty()) std::cout << "technique          " << search << "\n";
  std::cout << fmt::format(
      "designed dive: {} somersaults{}, {} twist{}, flight {} s\n"
      "  body and move      {}\n"
      "  angular momentum   l = {:.9f} kg m^2/s (kick-model estimate {:.3f})\n"
      "  tau1 (somersault)  {:.9f} s\n"
      "  tau2 (move)        {:.9f} s\n"
      "  tau3 (twisting)    {:.9f} s\n"
      "  tau4 (move back)   {:.9f} s{}\n"
      "  tau5 (somersault)  {:.9f} s\n"
      "  T_air              {:.9f} s\n"
      "  check              somersaults {:+.9f}, twists {:+.9f}, tilt {:.2e} rad, off axis "
      "{:.2e} rad\n",
      m, backward ? " backward" : "", n, n == 1 ? "" : "s", a.flight_time, r.description, d.l,
      d.kick_l, t.tau1, t.tau2, t.tau3, t.tau4, d.return_adjusted ? " (adjusted)" : "", t.tau5,
      t.flight_time(), d.check.somersaults(),
      (d.check.angles.twist - d.check.intervals.front().angles_start.twist) /
          (2 * std::numbers::pi),
      d.check.angles.tilt, d.off_axis);
  if (n > 0) {
    const design::MasterFormulaTerms& f = d.terms;
    std::cout << fmt::format(
        "  master formula     E_s = {:.6f} J, E2 = {:.6f} J, E_t = {:.6f} J, E4 = {:.6f} J, "
        "S = {:.6f} sr, S_- = {:.6f} sr\n",
        f.E_s, f.E2_mean, f.E_t, f.E4_mean, f.S, f.S_minus);
  }
  std::cout << "  wrote              " << a.out << "\n";
  return kSuccess;
}

struct ScanArgs {
  BodyArgs body;
  design::ScanOptions scan;
  std::string code, direction;
  bool somersaults_given = false;
  std::string csv;
  int threads = 0;
  bool no_progress = false;
};

// --code for the scan: the code's somersaults, direction and somersault shape, with rows up to
// its twists at least (every half twist for a code with an odd number of them).
std::optional<CodeTarget> ScanCode(const ScanArgs& a, design::ScanOptions* o) {
  if (a.code.empty()) {
    if (!a.direction.empty())
      throw BadInput("--direction goes with a FIG --code (it overrides the code's direction)");
    return std::nullopt;
  }
  if (a.somersaults_given) throw BadInput("--code gives the somersaults: leave out --somersaults");
  CodeTarget c = TargetOfCode({a.code, a.direction, false, o->flight_max});
  o->somersaults = c.target.somersaults;
  o->direction = c.target.direction;
  o->half_twists = c.target.plus_half_twist;
  const double twists = c.target.half_twists() / 2.0;
  if (o->max_twists < twists)
    throw BadInput(fmt::format("--max-twists {}: {} has {:g} twists; give at least {}",
                               o->max_twists, c.code.text, twists,
                               static_cast<int>(std::ceil(twists))));
  return c;
}

std::string HalfTurns(int h) { return fmt::format("{:g}", h / 2.0); }

int RunScan(const ScanArgs& a) {
  design::ScanOptions o = a.scan;
  o.design = OptionsOf(a.body);
  const std::optional<CodeTarget> coded = ScanCode(a, &o);
  const design::BodyPosition position = coded ? coded->position : design::BodyPosition::kStraight;
  const Resolved r = Resolve(a.body, position);
  if (coded) {
    try {
      design::CheckCodePosition(*coded, *r.body, r.technique);
    } catch (const design::DesignError& e) {
      return Report(e);
    }
  }
  std::string why;
  if (!o.IsValid(&why)) throw BadInput(why);
  std::optional<design::ScanResult> scanned;
  try {
    ProgressBar bar("scan", !a.no_progress);
    scanned = design::Scan(*r.body, r.technique, o, {a.threads, bar.Callback()});
  } catch (const design::DesignError& e) {
    return Report(e);
  }
  const design::ScanResult& s = *scanned;
  const std::string csv = design::ScanCsv(s);
  if (!a.csv.empty())
    WriteWhole(a.csv, csv);
  else
    std::cout << csv;
  const bool backward = o.direction == design::SomersaultDirection::kBackward;
  std::string report = fmt::format(
      "# {} somersaults{}, {}; flights of {} to {} s\n"
      "# twists  min somersaults  l_max kg m^2/s  min flight s  l for the range kg m^2/s\n"
      "#         (kick limit)     (end of curve)\n",
      o.somersaults, backward ? " backward" : "", r.description, o.flight_min, o.flight_max);
  for (const design::TwistLimit& lim : s.limits) {
    std::string range = lim.fits_range ? fmt::format("{:.3f} .. {:.3f}", lim.l_low, lim.l_high)
                                       : "none: " + lim.reason;
    using Limit = design::MinimumFlight::Limit;
    if (lim.half_twists > 0 && lim.reachable && lim.limit != Limit::kPureTwisting)
      range += lim.limit == Limit::kTwistsStopFitting
                   ? " (the curve ends where the twists stop fitting, tau3 = 0)"
                   : " (the curve ends where the timing solve stops converging)";
    report += fmt::format(
        "# {:>6}  {:15.3f}  {:>14}  {:>12}  {}\n", HalfTurns(lim.half_twists), lim.min_somersaults,
        std::isfinite(lim.l_max) ? fmt::format("{:.3f}", lim.l_max) : "-",
        std::isfinite(lim.min_flight_time) ? fmt::format("{:.3f}", lim.min_flight_time) : "-",
        range);
  }
  report += s.max_feasible_half_twists >= 0
                ? fmt::format("# largest feasible number of twists: {}\n",
                              HalfTurns(s.max_feasible_half_twists))
                : "# largest feasible number of twists: none\n";
  if (coded) {
    const int h = coded->target.half_twists();
    const auto lim = std::find_if(s.limits.begin(), s.limits.end(),
                                  [h](const design::TwistLimit& t) { return t.half_twists == h; });
    std::string verdict = "not reached on this l grid";
    if (lim != s.limits.end() && lim->reachable && std::isfinite(lim->min_flight_time))
      verdict = fmt::format("needs at least {:.3f} s of flight (at l = {:.3f} kg m^2/s)",
                            lim->min_flight_time, lim->l_max);
    if (lim != s.limits.end() && lim->fits_range)
      verdict += fmt::format("; flights of {} to {} s at l = {:.3f} .. {:.3f} kg m^2/s",
                             o.flight_min, o.flight_max, lim->l_low, lim->l_high);
    else if (lim != s.limits.end())
      verdict += fmt::format("; none in {} to {} s: {}", o.flight_min, o.flight_max, lim->reason);
    // the curve depends on tau1 + tau5 only, not on where the twist lies
    if (coded->twisting_somersault > 0 && h > 0)
      verdict += fmt::format(
          "; the twist in the {} somersault does not change the curve (only tau1 + tau5 "
          "counts); salto design checks that the twisting phase fits in it",
          design::Ordinal(coded->twisting_somersault));
    report += fmt::format("# {}: {}: {}\n", coded->code.text, coded->code.Describe(), verdict);
  }
  std::cout << report;
  return kSuccess;
}

}  // namespace

void RegisterDesign(CLI::App& app, std::vector<Command>* commands) {
  auto args = std::make_shared<DesignArgs>();
  CLI::App* cmd = app.add_subcommand(
      "design", "design a twisting somersault: find l and the stage timings (docs/design.md)");
  AddBodyOptions(cmd, &args->body, true);
  cmd->add_option("--somersaults", args->somersaults,
                  "m, somersaults (turns, > 0); with --twists, instead of --code");
  cmd->add_option("--twists", args->twists, "n, whole twists (>= 0); with --somersaults");
  cmd->add_option("--code", args->code,
                  "a World Aquatics dive number (5136D) or a FIG trampoline code (42/, 803<): "
                  "the somersaults, twists and direction (docs/dive-codes.md)");
  cmd->add_option("--direction", args->direction,
                  "forward or back: the direction of a FIG --code (FIG codes name none; by "
                  "default an odd number of half twists in the first somersault is forward)")
      ->check(CLI::IsMember({"forward", "back"}));
  cmd->add_option("--flight-time", args->flight_time, "T_air, s")->required();
  cmd->add_option("--out", args->out, "write the designed dive file here")->required();
  cmd->add_option("--name", args->name, "name of the dive in the file");
  cmd->add_flag("--quiet,-q", args->quiet, "print nothing on success");
  const CLI::Option* split = cmd->get_option("--split");
  commands->push_back({cmd, [args, split] {
                         args->split_given = split->count() > 0;
                         return RunDesign(*args);
                       }});
}

void RegisterScan(CLI::App& app, std::vector<Command>* commands) {
  auto args = std::make_shared<ScanArgs>();
  CLI::App* cmd = app.add_subcommand(
      "scan", "flight time against angular momentum for n = 0..N twists (docs/design.md)");
  AddBodyOptions(cmd, &args->body, false);
  const CLI::Option* somersaults =
      cmd->add_option("--somersaults", args->scan.somersaults,
                      fmt::format("m, somersaults (default {:g})", args->scan.somersaults));
  cmd->add_option("--max-twists", args->scan.max_twists,
                  fmt::format("N: rows for n = 0..N (default {})", args->scan.max_twists));
  cmd->add_flag("--half-twists", args->scan.half_twists,
                "rows every half twist (0, 0.5, ..., N); odd ones need a technique with its own "
                "--stop");
  cmd->add_option("--code", args->code,
                  "a World Aquatics dive number or FIG code instead of --somersaults: its "
                  "somersaults, direction and position (piked and tucked on --body human), rows "
                  "every half twist for an odd number of them, and a line saying what flight "
                  "its twists need (docs/dive-codes.md)");
  cmd->add_option("--direction", args->direction, "forward or back: the direction of a FIG --code")
      ->check(CLI::IsMember({"forward", "back"}));
  cmd->add_option("--l-min", args->scan.l_min,
                  fmt::format("smallest l, kg m^2/s (default {:g})", args->scan.l_min));
  cmd->add_option("--l-max", args->scan.l_max,
                  fmt::format("largest l, kg m^2/s (default {:g})", args->scan.l_max));
  cmd->add_option("--l-step", args->scan.l_step,
                  fmt::format("l step, kg m^2/s (default {:g})", args->scan.l_step));
  cmd->add_option("--flight-min", args->scan.flight_min,
                  fmt::format("shortest flight of the range for the largest n, s (default {:g})",
                              args->scan.flight_min));
  cmd->add_option(
      "--flight-max", args->scan.flight_max,
      fmt::format("longest flight of the range, s (default {:g})", args->scan.flight_max));
  cmd->add_option("--csv", args->csv, "write the CSV here instead of standard output");
  cmd->add_option("--threads", args->threads,
                  "worker threads, 0 = one per core (default); the result does not depend on it")
      ->transform(WholeNumberIn(0, 1024));
  cmd->add_flag("--no-progress", args->no_progress,
                "no progress bar (it is drawn only when standard error is a terminal)");
  commands->push_back({cmd, [args, somersaults] {
                         args->somersaults_given = somersaults->count() > 0;
                         return RunScan(*args);
                       }});
}

}  // namespace salto::cli
