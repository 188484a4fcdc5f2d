// Ranges of motion by coordinate name: the usual adult ranges (docs/optimise.md, "Joint
// ranges", with their sources) in the body models' sign conventions (docs/bodies.md), and the
// check that a technique stays inside them. The designer refuses a technique that leaves them
// (DesignOptions::within_ranges); the optimiser bounds its free coordinates by them.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "salto/body.hpp"
#include "salto/design/designer.hpp"

namespace salto::design {

/// The range of motion of the coordinates whose name ends in `suffix`, degrees.
struct RangeOfMotion {
  const char* suffix;  ///< e.g. "shoulder_abduction"
  double lo_deg;       ///< deg, the lower end
  double hi_deg;       ///< deg, the upper end (>= lo_deg)
  const char* note;    ///< what the ends mean, e.g. "20 deg across the body .. overhead"
};

/// Every range of motion, the table of docs/optimise.md ("Joint ranges").
std::span<const RangeOfMotion> RangesOfMotion();

/// The range of motion of a coordinate by its name's ending, or null when none is known (the
/// coordinates of a Yeadon or .bioMod body, named by their segments: CA1abduction, ...).
const RangeOfMotion* RangeOfMotionOf(std::string_view coordinate);

/// Why `technique` takes a coordinate outside its range of motion, in numbers (the angle, the
/// coordinate, the range and what its ends mean), or empty when every angle it reaches is
/// inside: every `from` and `to` of its changes and every `to` of its start and stop actions
/// (the moves' profiles do not overshoot their ends, motion.hpp). Coordinates without a known
/// range are not checked. Angles within 1e-9 rad of an end count as inside.
std::string OutsideRangesOfMotion(const Technique& technique);

}  // namespace salto::design
