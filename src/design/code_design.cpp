#include "salto/design/code_design.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace salto::design {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

std::string What(const DiveCode& d) { return fmt::format("{} ({})", d.text, d.Describe()); }

const char* ShapeName(BodyPosition p) { return p == BodyPosition::kPike ? "piked" : "tucked"; }

// The split that puts the twisting phase (stages 2-4) inside somersault k of a FIG code: at
// take-off for the first, at the end for the last, centred in between. Throws kUnreachable when
// the phase is longer than that somersault. `d` is a design with split 0 (the split changes
// neither l nor the stage 2-4 timings).
double SplitForSomersault(const CodeRequest& c, const Design& d) {
  const double m = c.target.somersaults;
  // turns of pure somersault (stages 1 and 5, at the rate l / I_yy)
  const double pure = d.l * (d.timings.tau1 + d.timings.tau5) / d.kick.somersault_inertia / kTwoPi;
  const double phase = m - pure;  // turns during stages 2-4
  const int k = c.twisting_somersault;
  const double window = std::min<double>(k, m) - (k - 1);
  if (phase > window)
    throw DesignError(DesignError::Kind::kUnreachable,
                      fmt::format("{}: the twist of the {} somersault does not fit in it: the "
                                  "twisting phase (the move, stage 3 and the move back) takes "
                                  "{:.3f} somersaults at l = {:.3f} kg m^2/s",
                                  c.code.text, Ordinal(k), phase, d.l));
  if (k == 1 || pure <= 0) return 0;
  if (k == c.somersault_digits) return 1;
  return std::clamp((k - 1 + (window - phase) / 2) / pure, 0.0, 1.0);
}

// A piked or tucked technique whose stop action cannot bring L_B back onto the axis at any
// (tau3, tau4) (the tuck's legs swing far forward: the body is strongly front-back asymmetric)
// leaves the momentum solve without a root. For a code that asks for the position this is no
// such dive with the technique: kUnreachable with the nearest approach at the momentum of a
// pure somersault in the flight. Returns when the core does converge there (the failure is
// elsewhere).
void RefuseUnreturnedPosition(const CodeRequest& c, const BodyModel& body, const Technique& t,
                              const DesignOptions& options) {
  const KickEstimate k = EstimateKick(body, t);
  const Target& target = c.target;
  const double l = kTwoPi * target.somersaults * k.somersault_inertia / target.flight_time;
  try {
    SolveTwistCoreHalfTwists(body, t, target.half_twists(), l, options, target.direction);
  } catch (const DesignError& e) {
    if (e.kind() != DesignError::Kind::kNoConvergence) return;
    throw DesignError(
        DesignError::Kind::kUnreachable,
        fmt::format("{}: the {} technique's stop action does not bring L_B back onto the "
                    "somersault axis: {}; the adjusted length of the stop action (tau4) is its "
                    "only freedom",
                    What(c.code), ShapeName(c.position), e.what()));
  }
}

}  // namespace

void CheckCodePosition(const CodeRequest& c, const BodyModel& body, const Technique& t) {
  if (c.position == BodyPosition::kStraight) return;
  const KickEstimate k = EstimateKick(body, t);
  const double share = k.somersault_inertia / k.twisting_shape_inertia;
  if (share <= kPositionShare) return;
  throw DesignError(
      DesignError::Kind::kUnreachable,
      fmt::format("{}: the {} somersault needs a somersault shape that turns with at most {:g} "
                  "of the moment of the shape it twists in; this technique's somersault shape "
                  "has I_yy = {:.3f} kg m^2, {:.2f} of the twisting shape's {:.3f} kg m^2 (the "
                  "human preset pikes and tucks at the hips: --body human, or hold the hips "
                  "with --move)",
                  What(c.code), ShapeName(c.position), kPositionShare, k.somersault_inertia, share,
                  k.twisting_shape_inertia));
}

CodeRequest RequestOfCode(const DiveCode& d, double flight_time) {
  CodeRequest c;
  c.code = d;
  if (d.position == Position::kPike) c.position = BodyPosition::kPike;
  if (d.position == Position::kTuck) c.position = BodyPosition::kTuck;
  int twisting = 0, twisting_count = 0;
  std::string per_somersault;
  for (size_t i = 0; i < d.half_twists_per_somersault.size(); ++i) {
    const int h = d.half_twists_per_somersault[i];
    per_somersault += fmt::format("{}{:g}", i == 0 ? "" : " + ", h / 2.0);
    if (h > 0) twisting = static_cast<int>(i) + 1, ++twisting_count;
  }
  if (twisting_count > 1)
    throw DesignError(
        DesignError::Kind::kBadRequest,
        fmt::format("{}: twists in {} somersaults ({} twists): the designer twists in one phase "
                    "(the move, stage 3 and the move back), so a code that twists in more than "
                    "one somersault is not designable yet",
                    What(d), twisting_count, per_somersault));
  c.somersault_digits = static_cast<int>(d.half_twists_per_somersault.size());
  if (c.somersault_digits >= 2) c.twisting_somersault = twisting;
  c.target.somersaults = d.somersaults();
  c.target.twists = d.half_twists / 2;
  c.target.plus_half_twist = d.half_twists % 2 == 1;
  c.target.flight_time = flight_time;
  c.target.direction =
      d.SomersaultSign() < 0 ? SomersaultDirection::kBackward : SomersaultDirection::kForward;
  return c;
}

Design DesignCodeDive(const BodyModel& body, const Technique& technique, const CodeRequest& request,
                      DesignOptions options, bool split_given, double* split) {
  if (request.twisting_somersault > 0 && split_given)
    throw DesignError(DesignError::Kind::kBadRequest,
                      fmt::format("split: {} places the twist in the {} somersault, which sets "
                                  "the split; leave the split out",
                                  What(request.code), Ordinal(request.twisting_somersault)));
  const Target& target = request.target;
  if (request.position != BodyPosition::kStraight) {
    CheckCodePosition(request, body, technique);
    // piked or tucked before and after the twist, unless the code or the split place it
    if (!split_given && request.twisting_somersault == 0) options.split = 0.5;
  }
  if (request.twisting_somersault > 0) options.split = 0;
  auto design = [&] {
    try {
      return DesignDive(body, technique, target, options);
    } catch (const DesignError& e) {
      if (e.kind() == DesignError::Kind::kNoConvergence &&
          request.position != BodyPosition::kStraight)
        RefuseUnreturnedPosition(request, body, technique, options);
      throw;
    }
  };
  Design d = design();
  if (request.twisting_somersault > 0 && target.half_twists() > 0) {
    options.split = SplitForSomersault(request, d);
    if (options.split != 0) d = design();
  }
  if (split) *split = options.split;
  return d;
}

}  // namespace salto::design
