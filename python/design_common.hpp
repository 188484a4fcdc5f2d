// The body and technique arguments that salto.design, salto.scan, salto.kick and salto.optimise
// share, resolved the way `salto design --body ... --move ...` resolves them
// (apps/design_inputs.hpp), and the results' pieces they share.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "salto/body.hpp"
#include "salto/design/designer.hpp"
#include "salto/design/dive_code.hpp"
#include "salto/dive.hpp"

namespace salto::python {

namespace py = pybind11;

struct ResolvedBody {
  std::shared_ptr<const BodyModel> model;
  const Dive* dive = nullptr;  ///< the dive the body came from (owned by Python), or null
  std::string preset;          ///< "one_arm_diver" or "human" when the body is a preset
};

/// `body` is a salto.Dive or the name of a preset ("one_arm_diver", "human"); other names
/// raise ValueError.
ResolvedBody ResolveBody(const py::object& body);

/// The technique of `moves`, a list of (coordinate, from, to) in rad, on `body`: given moves
/// replace a preset's technique (the preset's own when there are none: OneArmTechnique,
/// HumanTechnique); on a dive's body they are required, and the coordinates they do not name
/// hold the dive's take-off angles. Not checked against the body (Technique::Check).
/// moves_optional: a dive's body needs no moves (start moves or a contact tilt follow, or the
/// optimiser chooses the moves).
design::Technique MakeTechnique(const ResolvedBody& body, const py::object& moves, double move_time,
                                Profile profile, bool moves_optional = false);

/// The stage timings as salto.design and salto.optimise return them: tau1 .. tau5 and
/// flight_time, s.
py::dict TimingsDict(const design::Timings& t);

/// `code` (a World Aquatics dive number or a FIG code) read with `direction` ("forward", "back"
/// or "": a FIG code's own default), as the command line reads --code with --direction
/// (apps/design_inputs.hpp); ValueError with the parser's message, for an unknown direction, and
/// for a direction given with a World Aquatics number (which names its own).
design::DiveCode ParseCodeArg(const std::string& code, const std::string& direction);

/// Raises salto.DesignError for `error` with `prefix` before the message a front shows
/// (design::Describe), keeping its kind.
[[noreturn]] void RaiseDesignError(const design::DesignError& error, const std::string& prefix);

}  // namespace salto::python
