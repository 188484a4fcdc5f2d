// The designer's own search among the techniques a body's coordinates allow: when the default
// technique does not land a dive, the next one of a fixed list is tried, in a fixed order, and
// the first that lands is chosen (docs/design.md, "The search among techniques"). The list
// grows from the preset's arm action by what lowers the somersaults per twist most for the
// human (docs/design.md, "Three and four twists"): the arms from a T with the right arm across
// the hips, then the left leg crossed as well.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "salto/body.hpp"
#include "salto/design/designer.hpp"

namespace salto::design {

/// One technique of the search, with a name for the report.
struct TechniqueCandidate {
  std::string name;     ///< e.g. "arms from a T, the right one across the hips"
  Technique technique;  ///< in the somersault position asked for
};

/// The techniques the body's coordinates allow, in the order the search tries them: the human
/// preset's (HumanTechniqueIn), then, where the body has left and right shoulder abduction,
/// the arms from a T (90 deg) with the right arm down and 20 deg across the hips while the left
/// goes overhead, then where it also has left hip abduction the left leg crossed 20 deg over the
/// right as well. A piked position adds the hips opening to straight and closing again to each;
/// a tucked one has the preset's technique alone (no arm action returns L_B onto the axis from
/// the tuck: the legs' swing dominates, docs/design.md). Every angle is inside the ranges of motion
/// (joint_ranges.hpp). A body without those coordinates (the one-arm diver) has its preset's
/// technique alone. `move_time` (s) is the duration of the moves.
std::vector<TechniqueCandidate> CandidateTechniques(const BodyModel& body, BodyPosition position,
                                                    double move_time = 0.25);

/// What the search found: the dive of the first candidate that lands, which one it was, and
/// why each one before it did not (their DesignError messages, Describe form).
struct SearchResult {
  std::optional<Design> design;      ///< the dive designed (always set on return)
  int chosen = 0;                    ///< index of the candidate designed
  std::vector<std::string> refused;  ///< per candidate before `chosen`: "name: reason"
};

/// Designs with each candidate in turn by `design_one` (DesignDive or DesignCodeDive with the
/// caller's target and options) until one lands. A DesignError kBadRequest of the first
/// candidate ends the search (the request itself is bad); other kinds move on to the next. When
/// none lands, rethrows the first candidate's error with the others' reasons appended
/// ("; other techniques: NAME: REASON; ..."), of the first one's kind. Deterministic: the same
/// candidates in the same order give the same dive.
SearchResult SearchTechniques(const std::vector<TechniqueCandidate>& candidates,
                              const std::function<Design(const Technique&)>& design_one);

}  // namespace salto::design
