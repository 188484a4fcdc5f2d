#include "salto/design/technique_search.hpp"

#include <fmt/format.h>

#include <numbers>

namespace salto::design {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// The position's hips (and knees) opening to straight in the start action and closing in the
// stop action, as HumanTechniqueIn adds them.
void AddPosition(BodyPosition position, Technique* t) {
  if (position == BodyPosition::kStraight) return;
  const double hips = position == BodyPosition::kPike ? kPikeHipFlexion : kTuckHipFlexion;
  for (const char* side : {"left_", "right_"}) {
    t->changes.push_back({std::string(side) + "hip_flexion", hips, 0});
    if (position == BodyPosition::kTuck)
      t->changes.push_back({std::string(side) + "knee_flexion", kTuckKneeFlexion, 0});
  }
}

}  // namespace

std::vector<TechniqueCandidate> CandidateTechniques(const BodyModel& body, BodyPosition position,
                                                    double move_time) {
  auto has = [&](const char* c) { return body.FindCoordinate(c) >= 0; };
  std::vector<TechniqueCandidate> out;
  if (has("right_arm_abduction") && !has("right_shoulder_abduction")) {
    out.push_back({"the right arm down from overhead", OneArmTechnique(move_time)});
    return out;
  }
  out.push_back({"the right arm down from overhead", HumanTechniqueIn(position, move_time)});
  // the tuck's stop action brings L_B back with none of the arm actions (the legs' swing
  // dominates the front-back asymmetry): the others would only repeat its refusal
  if (position == BodyPosition::kTuck) return out;
  if (!has("right_shoulder_abduction") || !has("left_shoulder_abduction")) return out;
  Technique t_arms{{{"right_shoulder_abduction", 90 * kDeg, -20 * kDeg},
                    {"left_shoulder_abduction", 90 * kDeg, 180 * kDeg}},
                   move_time,
                   Profile::kCosine};
  if (has("left_hip_abduction")) {
    Technique crossed = t_arms;
    crossed.changes.push_back({"left_hip_abduction", 0, -20 * kDeg});
    AddPosition(position, &crossed);
    AddPosition(position, &t_arms);
    out.push_back({"arms from a T, the right one across the hips", t_arms});
    out.push_back({"arms from a T, the right one across the hips, the left leg crossed", crossed});
  } else {
    AddPosition(position, &t_arms);
    out.push_back({"arms from a T, the right one across the hips", t_arms});
  }
  return out;
}

SearchResult SearchTechniques(const std::vector<TechniqueCandidate>& candidates,
                              const std::function<Design(const Technique&)>& design_one) {
  if (candidates.empty())
    throw DesignError(DesignError::Kind::kBadRequest, "no technique to search among");
  SearchResult result;
  std::optional<DesignError> first;
  for (size_t i = 0; i < candidates.size(); ++i) {
    try {
      result.design.emplace(design_one(candidates[i].technique));
      result.chosen = static_cast<int>(i);
      return result;
    } catch (const DesignError& e) {
      if (i == 0) {
        if (e.kind() == DesignError::Kind::kBadRequest) throw;
        first.emplace(e);
      }
      result.refused.push_back(fmt::format("{}: {}", candidates[i].name, Describe(e)));
    }
  }
  std::string others;
  for (size_t i = 1; i < result.refused.size(); ++i)
    others += (others.empty() ? "" : "; ") + result.refused[i];
  throw DesignError(first->kind(), others.empty() ? std::string(first->what())
                                                  : fmt::format("{}; other techniques: {}",
                                                                first->what(), others));
}

}  // namespace salto::design
