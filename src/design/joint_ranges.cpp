#include "salto/design/joint_ranges.hpp"

#include <fmt/format.h>

#include <array>
#include <numbers>

namespace salto::design {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// An angle this close to an end of its range (rad) is inside: the techniques' angles are typed
// in degrees and converted, which rounds by ~1e-16 rad.
constexpr double kEndSlack = 1e-9;

// Usual adult ranges of motion (docs/optimise.md, "Joint ranges"), in the body models' signs
// (docs/bodies.md): abduction away from the midline, flexion forward, knees bending back.
constexpr std::array<RangeOfMotion, 7> kRanges = {{
    {"shoulder_abduction", -20, 180, "20 deg across the body .. overhead"},
    {"arm_abduction", -20, 180, "20 deg across the body .. overhead"},
    {"shoulder_flexion", -40, 180, "40 deg behind the body .. overhead in front"},
    {"elbow_flexion", 0, 145, "straight .. fully bent"},
    {"hip_flexion", -20, 120, "20 deg extended .. thigh to the chest"},
    {"hip_abduction", -20, 45, "20 deg crossed over the other leg .. 45 deg out"},
    {"knee_flexion", 0, 135, "straight .. fully bent"},
}};

bool EndsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

}  // namespace

std::span<const RangeOfMotion> RangesOfMotion() { return kRanges; }

const RangeOfMotion* RangeOfMotionOf(std::string_view coordinate) {
  for (const RangeOfMotion& r : kRanges)
    if (EndsWith(coordinate, r.suffix)) return &r;
  return nullptr;
}

std::string OutsideRangesOfMotion(const Technique& technique) {
  auto check = [](const std::string& coordinate, double angle, const char* what) -> std::string {
    const RangeOfMotion* r = RangeOfMotionOf(coordinate);
    if (!r || (angle >= r->lo_deg * kDeg - kEndSlack && angle <= r->hi_deg * kDeg + kEndSlack))
      return "";
    return fmt::format(
        "{} {:.4g} deg ({}) is outside the range of motion [{:g}, {:g}] deg of {} ({}; "
        "docs/optimise.md, \"Joint ranges\")",
        coordinate, angle / kDeg, what, r->lo_deg, r->hi_deg, coordinate, r->note);
  };
  for (const ShapeChange& c : technique.changes) {
    if (std::string why = check(c.coordinate, c.from, "the somersault shape"); !why.empty())
      return why;
    if (std::string why = check(c.coordinate, c.to, "the twisting shape"); !why.empty()) return why;
  }
  for (const ActionMove& m : technique.start)
    if (std::string why = check(m.coordinate, m.to, "a move of the start action"); !why.empty())
      return why;
  for (const ActionMove& m : technique.stop)
    if (std::string why = check(m.coordinate, m.to, "a move of the stop action"); !why.empty())
      return why;
  return "";
}

}  // namespace salto::design
