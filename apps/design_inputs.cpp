#include "design_inputs.hpp"

#include "command.hpp"
#include "salto/presets/human.hpp"
#include "salto/presets/one_arm_diver.hpp"

namespace salto::cli {

DesignBody LoadDesignBody(const std::string& name, design::BodyPosition position,
                          double move_time) {
  DesignBody b;
  if (name == "one_arm_diver") {
    b.model = std::make_unique<BodyModel>(BodyModel::Build(OneArmDiver()));
    b.preset = design::OneArmTechnique(move_time);
  } else if (name == "human") {
    b.model = std::make_unique<BodyModel>(BodyModel::Build(Human()));
    b.preset = design::HumanTechniqueIn(position, move_time);
  } else {
    b.dive.emplace(LoadBody(name));
    if (b.dive->duration == 0) b.body_file = name;
    b.model = std::make_unique<BodyModel>(b.dive->body);
  }
  return b;
}

design::Technique TechniqueOn(const DesignBody& body, const std::vector<design::ShapeChange>& moves,
                              double move_time, Profile profile) {
  return design::ComposeTechnique(*body.model, body.preset, moves,
                                  body.dive ? &body.dive->motion : nullptr, move_time, profile);
}

design::DiveCode ParseCode(const std::string& code, const std::string& direction) {
  design::DiveCodeOptions options;
  if (direction == "forward") options.fig_direction = design::Direction::kForward;
  if (direction == "back") options.fig_direction = design::Direction::kBack;
  try {
    return design::ParseDiveCode(code, options);
  } catch (const design::DiveCodeError& e) {
    throw BadInput(e.what());
  }
}

std::string NameOption(const std::string& name) {
  if (name.empty()) return "";
  std::string quoted = " --name '";
  for (char c : name) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace salto::cli
