// The designer and the scan in Python (design/designer.hpp, design/scan.hpp): what
// `salto design` and `salto scan` compute, with the same messages. DesignError becomes
// salto.DesignError (a ValueError) whose text is what the command line prints after "salto: ".
#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <tuple>

#include "common.hpp"
#include "design_common.hpp"
#include "salto/design/code_design.hpp"
#include "salto/design/designer.hpp"
#include "salto/design/dive_code.hpp"
#include "salto/design/scan.hpp"
#include "salto/design/technique_search.hpp"
#include "salto/presets/human.hpp"
#include "salto/presets/one_arm_diver.hpp"

namespace salto::python {

ResolvedBody ResolveBody(const py::object& body) {
  ResolvedBody r;
  if (py::isinstance<Dive>(body)) {
    r.dive = body.cast<const Dive*>();
    // not owning: the dive (held by the caller's arguments) outlives the call
    r.model = std::shared_ptr<const BodyModel>(std::shared_ptr<const BodyModel>(), &r.dive->body);
    return r;
  }
  const std::string name = py::str(body);
  if (name == "one_arm_diver")
    r.model = std::make_shared<const BodyModel>(BodyModel::Build(OneArmDiver()));
  else if (name == "human")
    r.model = std::make_shared<const BodyModel>(BodyModel::Build(Human()));
  else
    throw py::value_error("body: found '" + name +
                          "'; expected one_arm_diver, human, a salto.Dive or a dive file");
  r.preset = name;
  return r;
}

design::Technique MakeTechnique(const ResolvedBody& body, const py::object& moves_arg,
                                double move_time, Profile profile, bool moves_optional) {
  std::vector<design::ShapeChange> moves;
  for (const auto& [coordinate, from, to] :
       moves_arg.cast<std::vector<std::tuple<std::string, double, double>>>())
    moves.push_back({coordinate, from, to});
  const bool from_dive = body.preset != "one_arm_diver" && body.preset != "human";
  if (from_dive && moves.empty() && !moves_optional)
    throw design::DesignError(design::DesignError::Kind::kBadRequest,
                              "a body from a dive needs its twist-starting move: give "
                              "moves=[(COORD, FROM_DEG, TO_DEG)]");
  const design::Technique base = body.preset == "one_arm_diver" ? design::OneArmTechnique(move_time)
                                 : body.preset == "human"       ? design::HumanTechnique(move_time)
                                                                : design::Technique{};
  return design::ComposeTechnique(*body.model, base, moves,
                                  from_dive ? &body.dive->motion : nullptr, move_time, profile);
}

py::dict TimingsDict(const design::Timings& t) {
  py::dict d;
  d["tau1"] = t.tau1;
  d["tau2"] = t.tau2;
  d["tau3"] = t.tau3;
  d["tau4"] = t.tau4;
  d["tau5"] = t.tau5;
  d["flight_time"] = t.flight_time();
  return d;
}

design::DiveCode ParseCodeArg(const std::string& code, const std::string& direction) {
  design::DiveCodeOptions options;
  if (direction == "forward")
    options.fig_direction = design::Direction::kForward;
  else if (direction == "back")
    options.fig_direction = design::Direction::kBack;
  else if (!direction.empty())
    throw py::value_error("direction: found '" + direction +
                          "'; expected forward or back (the direction of a FIG code)");
  design::DiveCode d;
  try {
    d = design::ParseDiveCode(code, options);
  } catch (const design::DiveCodeError& e) {
    throw py::value_error(std::string("code: ") + e.what());
  }
  if (d.notation == design::Notation::kWorldAquatics && !direction.empty())
    throw py::value_error(fmt::format(
        "direction: {} is a World Aquatics dive number, which names its direction ({}); "
        "direction is for FIG codes",
        d.text, design::DirectionName(d.direction)));
  return d;
}

namespace {

Profile ProfileOf(const std::string& name) {
  if (const std::optional<Profile> profile = ProfileNamed(name)) return *profile;
  throw py::value_error("profile: found '" + name + "'; expected cosine, quintic or linear");
}

design::DesignOptions OptionsOf(const std::string& return_timing, double split) {
  design::DesignOptions o;
  o.split = split;
  if (const std::optional<design::ReturnTiming> timing = design::ReturnTimingNamed(return_timing)) {
    o.return_timing = *timing;
    return o;
  }
  throw py::value_error("return_timing: found '" + return_timing +
                        "'; expected auto, mirror or adjust");
}

const char* KindName(design::DesignError::Kind kind) {
  using K = design::DesignError::Kind;
  switch (kind) {
    case K::kBadRequest:
      return "bad_request";
    case K::kNotSteady:
      return "not_steady";
    case K::kNoTwist:
      return "no_twist";
    case K::kUnreachable:
      return "unreachable";
    case K::kFlightTooShort:
      return "flight_too_short";
    case K::kAsymmetric:
      return "asymmetric";
    case K::kNoConvergence:
      break;
  }
  return "no_convergence";
}

const char* LimitName(design::MinimumFlight::Limit limit) {
  using L = design::MinimumFlight::Limit;
  switch (limit) {
    case L::kPureTwisting:
      return "pure_twisting";
    case L::kTwistsStopFitting:
      return "twists_stop_fitting";
    case L::kSolverLimit:
      break;
  }
  return "solver_limit";
}

py::dict KickEstimateDict(const design::KickEstimate& k) {
  py::dict d;
  d["tilt"] = k.tilt;
  d["somersault_inertia"] = k.somersault_inertia;
  d["e_s"] = k.e_s;
  d["e_t"] = k.e_t;
  d["period"] = k.period;
  d["solid_angle"] = k.solid_angle;
  d["rotation"] = k.rotation;
  d["twisting"] = k.twisting;
  d["twisting_shape_inertia"] = k.twisting_shape_inertia;
  return d;
}

py::dict DesignDict(design::Design& d) {
  py::dict out;
  py::dict target, terms;
  target["somersaults"] = d.target.somersaults;
  target["twists"] = d.target.twists;
  target["flight_time"] = d.target.flight_time;
  target["plus_half_twist"] = d.target.plus_half_twist;
  target["direction"] =
      d.target.direction == design::SomersaultDirection::kBackward ? "backward" : "forward";
  const design::MasterFormulaTerms& f = d.terms;
  terms["E_s"] = f.E_s;
  terms["E2_mean"] = f.E2_mean;
  terms["E_t"] = f.E_t;
  terms["E4_mean"] = f.E4_mean;
  terms["S"] = f.S;
  terms["S_minus"] = f.S_minus;
  terms["dynamic"] = f.dynamic;
  out["target"] = target;
  out["l"] = d.l;
  out["timings"] = TimingsDict(d.timings);
  out["return_adjusted"] = d.return_adjusted;
  out["kick"] = KickEstimateDict(d.kick);
  out["kick_l"] = d.kick_l;
  out["terms"] = terms;
  out["check"] = ResultDict(d.dive, d.check);
  out["somersault_error"] = d.somersault_error;
  out["twist_error"] = d.twist_error;
  out["off_axis"] = d.off_axis;
  out["simulations"] = d.simulations;
  out["dive"] = py::cast(std::move(d.dive));
  return out;
}

py::dict ScanDict(const design::ScanResult& s) {
  const size_t n = s.rows.size();
  py::array_t<int> twists(static_cast<py::ssize_t>(n)), half(static_cast<py::ssize_t>(n));
  py::array_t<bool> feasible(static_cast<py::ssize_t>(n));
  std::vector<double> l(n), flight(n), pure(n), tau3(n), tau4(n);
  for (size_t i = 0; i < n; ++i) {
    const design::ScanRow& r = s.rows[i];
    twists.mutable_data()[i] = r.twists;
    half.mutable_data()[i] = r.half_twists;
    feasible.mutable_data()[i] = r.feasible;
    l[i] = r.l;
    flight[i] = r.flight_time;
    pure[i] = r.pure_somersault;
    tau3[i] = r.tau3;
    tau4[i] = r.tau4;
  }
  py::dict rows;
  rows["twists"] = twists;
  rows["half_twists"] = half;
  rows["l"] = Array(l);
  rows["flight_time"] = Array(flight);
  rows["pure_somersault"] = Array(pure);
  rows["tau3"] = Array(tau3);
  rows["tau4"] = Array(tau4);
  rows["feasible"] = feasible;
  py::list limits;
  for (const design::TwistLimit& lim : s.limits) {
    py::dict d;
    d["twists"] = lim.twists;
    d["half_twists"] = lim.half_twists;
    d["reachable"] = lim.reachable;
    d["min_somersaults"] = lim.min_somersaults;
    d["l_max"] = lim.l_max;
    d["limit"] = LimitName(lim.limit);
    d["min_flight_time"] = lim.min_flight_time;
    d["fits_range"] = lim.fits_range;
    d["l_low"] = lim.l_low;
    d["l_high"] = lim.l_high;
    d["reason"] = lim.reason;
    limits.append(d);
  }
  py::dict options;
  const design::ScanOptions& o = s.options;
  options["somersaults"] = o.somersaults;
  options["max_twists"] = o.max_twists;
  options["half_twists"] = o.half_twists;
  options["direction"] =
      o.direction == design::SomersaultDirection::kBackward ? "backward" : "forward";
  options["l_min"] = o.l_min;
  options["l_max"] = o.l_max;
  options["l_step"] = o.l_step;
  options["flight_min"] = o.flight_min;
  options["flight_max"] = o.flight_max;
  py::dict out;
  out["rows"] = rows;
  out["limits"] = limits;
  out["max_feasible_twists"] = s.max_feasible_twists;
  out["max_feasible_half_twists"] = s.max_feasible_half_twists;
  out["options"] = options;
  return out;
}

py::object* design_error = nullptr;  // salto.DesignError, set once, never freed

}  // namespace

void RaiseDesignError(const design::DesignError& error, const std::string& prefix) {
  py::object exc = (*design_error)(prefix + design::Describe(error));
  exc.attr("kind") = KindName(error.kind());
  PyErr_SetObject(design_error->ptr(), exc.ptr());
  throw py::error_already_set();
}

void RegisterDesign(py::module_& m) {
  {
    // the defaults of salto.design and salto.scan (salto/__init__.py)
    const design::Target target;
    const design::Technique technique;
    const design::ScanOptions scan_options;
    py::dict design, scan;
    design["somersaults"] = target.somersaults;
    design["twists"] = target.twists;
    design["flight_time"] = target.flight_time;
    design["contact_tilt"] = technique.contact_tilt * 180 / std::numbers::pi;  // deg
    design["direction"] =
        target.direction == design::SomersaultDirection::kBackward ? "backward" : "forward";
    design["plus_half_twist"] = target.plus_half_twist;
    // the fronts refuse techniques outside the ranges of motion unless told otherwise
    design["joint_ranges"] = true;
    scan["somersaults"] = scan_options.somersaults;
    scan["max_twists"] = scan_options.max_twists;
    scan["half_twists"] = scan_options.half_twists;
    // as `salto scan`: techniques outside the ranges of motion are refused unless told otherwise
    scan["joint_ranges"] = true;
    scan["l_min"] = scan_options.l_min;
    scan["l_max"] = scan_options.l_max;
    scan["l_step"] = scan_options.l_step;
    scan["flight_min"] = scan_options.flight_min;
    scan["flight_max"] = scan_options.flight_max;
    scan["threads"] = ParallelOptions{}.threads;
    for (auto [d, o] :
         {std::pair{&design, design::DesignOptions{}}, std::pair{&scan, scan_options.design}}) {
      (*d)["move_time"] = technique.move_time;
      (*d)["profile"] = ProfileName(technique.profile);
      (*d)["return_timing"] = design::ReturnTimingName(o.return_timing);
      (*d)["split"] = o.split;
    }
    py::dict defaults = m.attr("_DEFAULTS");
    defaults["design"] = design;
    defaults["scan"] = scan;
  }

  design_error =
      new py::object(py::exception<design::DesignError>(m, "DesignError", PyExc_ValueError));
  design_error->attr("__doc__") =
      "No such dive, or a request out of range: str() is what `salto design` prints after "
      "\"salto: \"; attribute kind: bad_request, not_steady, no_twist, unreachable, "
      "flight_too_short, asymmetric or no_convergence.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const design::DesignError& e) {
      py::object exc = (*design_error)(design::Describe(e));
      exc.attr("kind") = KindName(e.kind());
      PyErr_SetObject(design_error->ptr(), exc.ptr());
    }
  });

  py::class_<design::ScanResult>(m, "_NativeScan");

  m.def(
      "_design",
      [](const py::object& body_arg, double somersaults, int twists, double flight_time,
         double move_time, const py::object& moves, const std::string& profile,
         const std::string& return_timing, const py::object& split, const py::object& name,
         const py::object& start, const py::object& stop, double contact_tilt,
         const std::string& direction, bool plus_half_twist, const std::string& code,
         bool joint_ranges) {
        const ResolvedBody body = ResolveBody(body_arg);
        design::Target target{somersaults, twists, flight_time};
        target.plus_half_twist = plus_half_twist;
        if (direction == "backward")
          target.direction = design::SomersaultDirection::kBackward;
        else if (direction != "forward")
          throw py::value_error("direction: found '" + direction +
                                "'; expected forward or backward");
        // a code sets the target, the somersault shape and where the twist lies, as --code
        std::optional<design::CodeRequest> request;
        if (!code.empty()) {
          try {
            request = design::RequestOfCode(design::ParseDiveCode(code), flight_time);
          } catch (const design::DiveCodeError& e) {
            throw py::value_error(std::string("code: ") + e.what());
          }
          target = request->target;
        }
        const design::BodyPosition shape =
            request ? request->position : design::BodyPosition::kStraight;
        design::Technique t;
        if (body.preset == "human" && shape != design::BodyPosition::kStraight &&
            py::len(moves) == 0)
          t = design::ComposeTechnique(*body.model, design::HumanTechniqueIn(shape, move_time), {},
                                       nullptr, move_time, ProfileOf(profile));
        else
          t = MakeTechnique(body, moves, move_time, ProfileOf(profile),
                            py::len(start) > 0 || contact_tilt != 0);
        const Profile p = ProfileOf(profile);
        for (const auto& [coordinate, to, at, duration] :
             start.cast<std::vector<std::tuple<std::string, double, double, double>>>())
          t.start.push_back({coordinate, to, at, duration, p});
        for (const auto& [coordinate, to, at, duration] :
             stop.cast<std::vector<std::tuple<std::string, double, double, double>>>())
          t.stop.push_back({coordinate, to, at, duration, p});
        t.contact_tilt = contact_tilt;
        design::DesignOptions o = OptionsOf(
            return_timing, split.is_none() ? design::DesignOptions{}.split : split.cast<double>());
        o.within_ranges = joint_ranges;
        auto design_one = [&](const design::Technique& technique) {
          return request
                     ? design::DesignCodeDive(*body.model, technique, *request, o, !split.is_none())
                     : design::DesignDive(*body.model, technique, target, o);
        };
        // the human preset's own technique: the search among the body's others, as the command
        const bool search = body.preset == "human" && py::len(moves) == 0 && py::len(start) == 0 &&
                            py::len(stop) == 0 && contact_tilt == 0;
        std::vector<design::TechniqueCandidate> candidates;
        if (search) {
          candidates = design::CandidateTechniques(*body.model, shape, move_time);
          for (design::TechniqueCandidate& c : candidates) c.technique.profile = p;
        }
        std::optional<design::Design> d;
        {
          py::gil_scoped_release release;
          if (search)
            d = std::move(design::SearchTechniques(candidates, design_one).design);
          else
            d.emplace(design_one(t));
        }
        if (!name.is_none()) d->dive.name = name.cast<std::string>();
        return DesignDict(*d);
      },
      py::arg("body"), py::arg("somersaults"), py::arg("twists"), py::arg("flight_time"),
      py::arg("move_time"), py::arg("moves"), py::arg("profile"), py::arg("return_timing"),
      py::arg("split"), py::arg("name"), py::arg("start"), py::arg("stop"), py::arg("contact_tilt"),
      py::arg("direction"), py::arg("plus_half_twist"), py::arg("code"), py::arg("joint_ranges"));

  m.def(
      "_scan",
      [](const py::object& body_arg, double somersaults, int max_twists, double l_min, double l_max,
         double l_step, double flight_min, double flight_max, double move_time,
         const py::object& moves, const std::string& profile, const std::string& return_timing,
         double split, int threads, py::object progress, const std::string& code,
         const std::string& direction, bool half_twists, bool joint_ranges, const py::object& start,
         const py::object& stop) {
        if (threads < 0) throw py::value_error("threads must be >= 0 (0: one per core)");
        const ResolvedBody body = ResolveBody(body_arg);
        design::ScanOptions o;
        o.somersaults = somersaults;
        o.max_twists = max_twists;
        o.half_twists = half_twists;
        o.l_min = l_min;
        o.l_max = l_max;
        o.l_step = l_step;
        o.flight_min = flight_min;
        o.flight_max = flight_max;
        o.design = OptionsOf(return_timing, split);
        o.design.within_ranges = joint_ranges;
        // a code sets the somersaults, the direction and the somersault shape, as --code, with
        // rows every half twist for an odd number of them and rows up to its twists at least
        std::optional<design::CodeRequest> request;
        if (!code.empty()) {
          request = design::RequestOfCode(ParseCodeArg(code, direction), flight_max);
          o.somersaults = request->target.somersaults;
          o.direction = request->target.direction;
          o.half_twists = half_twists || request->target.plus_half_twist;
          const double twists = request->target.half_twists() / 2.0;
          if (max_twists < twists)
            throw py::value_error(fmt::format("max_twists {}: {} has {:g} twists; give at least {}",
                                              max_twists, request->code.text, twists,
                                              static_cast<int>(std::ceil(twists))));
        }
        const design::BodyPosition shape =
            request ? request->position : design::BodyPosition::kStraight;
        const Profile p = ProfileOf(profile);
        design::Technique t;
        if (body.preset == "human" && shape != design::BodyPosition::kStraight) {
          // the human preset's technique in the code's shape; given moves replace it, as --move
          std::vector<design::ShapeChange> changes;
          for (const auto& [coordinate, from, to] :
               moves.cast<std::vector<std::tuple<std::string, double, double>>>())
            changes.push_back({coordinate, from, to});
          t = design::ComposeTechnique(*body.model, design::HumanTechniqueIn(shape, move_time),
                                       changes, nullptr, move_time, p);
        } else
          t = MakeTechnique(body, moves, move_time, p, py::len(start) > 0);
        for (const auto& [coordinate, to, at, duration] :
             start.cast<std::vector<std::tuple<std::string, double, double, double>>>())
          t.start.push_back({coordinate, to, at, duration, p});
        for (const auto& [coordinate, to, at, duration] :
             stop.cast<std::vector<std::tuple<std::string, double, double, double>>>())
          t.stop.push_back({coordinate, to, at, duration, p});
        if (request) design::CheckCodePosition(*request, *body.model, t);
        Progress report(std::move(progress));
        design::ScanResult s;
        {
          py::gil_scoped_release release;
          s = design::Scan(*body.model, t, o, {threads, report.Fn()});
        }
        py::dict d = ScanDict(s);
        return py::make_tuple(d, std::move(s));
      },
      py::arg("body"), py::arg("somersaults"), py::arg("max_twists"), py::arg("l_min"),
      py::arg("l_max"), py::arg("l_step"), py::arg("flight_min"), py::arg("flight_max"),
      py::arg("move_time"), py::arg("moves"), py::arg("profile"), py::arg("return_timing"),
      py::arg("split"), py::arg("threads"), py::arg("progress"), py::arg("code"),
      py::arg("direction"), py::arg("half_twists"), py::arg("joint_ranges"), py::arg("start"),
      py::arg("stop"));

  m.def("_scan_csv", &design::ScanCsv, py::arg("scan"));
}

}  // namespace salto::python
