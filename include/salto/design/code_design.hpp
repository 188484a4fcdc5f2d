// A dive designed from its code (dive_code.hpp): what the code asks of the designer (somersaults,
// twists, direction, the somersault position, and for a FIG code the somersault the twist lies
// in), and the design that meets it, placing the twisting phase inside that somersault. The
// command line (`salto design --code`) and Python (`salto.design(code=...)`) share it, with the
// same refusals. docs/design.md, "Dive codes and direction".
#pragma once

#include "salto/body.hpp"
#include "salto/design/designer.hpp"
#include "salto/design/dive_code.hpp"

namespace salto::design {

/// What a dive code asks of the designer.
struct CodeRequest {
  DiveCode code;  ///< the parsed code
  Target target;  ///< somersaults, twists (with the half), direction and the flight time
  /// A FIG code that twists in one of several somersaults: which one (1-based; 0 when the code
  /// leaves the placement open: World Aquatics, or a FIG single somersault).
  int twisting_somersault = 0;
  int somersault_digits =
      0;  ///< FIG: the somersaults the code gives twists for (0: World Aquatics)
  BodyPosition position = BodyPosition::kStraight;  ///< the somersault shape the code names
};

/// The request of `code` with flight time T (s). Throws DesignError kBadRequest for a FIG code
/// that twists in more than one somersault (the designer twists in one phase), with the twists
/// of each somersault.
CodeRequest RequestOfCode(const DiveCode& code, double flight_time);

/// A piked or tucked code needs a somersault shape that turns with at most this share of the
/// moment I_yy of the shape it twists in (the human's pike holds 0.62 of it, its tuck 0.53; a
/// layout with one arm overhead 1.05).
inline constexpr double kPositionShare = 0.8;

/// Throws DesignError kUnreachable when the technique's somersault shape is not piked or tucked
/// enough for a piked or tucked code (its I_yy above kPositionShare of the twisting shape's),
/// with both moments; returns for other codes and shapes that are.
void CheckCodePosition(const CodeRequest& request, const BodyModel& body,
                       const Technique& technique);

/// Designs the code's dive with `technique` (whose somersault shape should be the code's
/// position: HumanTechniqueIn for the human preset). `options.split` is used as given when
/// `split_given`; otherwise a FIG code's twisting somersault sets it (the twisting phase at
/// take-off for the first somersault, at the end for the last, centred in between) and a piked
/// or tucked World Aquatics code takes 0.5 (piked or tucked before and after the twist).
/// *split, when not null, receives the split used. Throws DesignError: kBadRequest for a split
/// given with a FIG code that places its twist; kUnreachable ("no such dive") when the
/// somersault shape is not piked or tucked enough (kPositionShare, with both moments), when the
/// twisting phase is longer than the somersault the code names (in somersaults, at l), or when
/// the piked or tucked technique's stop action cannot bring L_B back onto the axis (the nearest
/// approach); and whatever DesignDive throws.
Design DesignCodeDive(const BodyModel& body, const Technique& technique, const CodeRequest& request,
                      DesignOptions options, bool split_given, double* split = nullptr);

}  // namespace salto::design
