// What salto design, salto scan and salto optimise start from, read the same way for all three:
// the body of --body (a preset with its own technique, or the body of a dive or body file that
// holds the file's take-off angles) and a dive code with its --direction.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "salto/body.hpp"
#include "salto/design/designer.hpp"
#include "salto/design/dive_code.hpp"
#include "salto/dive.hpp"

namespace salto::cli {

/// The body of a --body argument.
struct DesignBody {
  std::unique_ptr<BodyModel> model;
  /// The file's dive when the body came from a file (its motion at 0 holds the take-off angles).
  std::optional<Dive> dive;
  /// The file when it holds a body on its own (its dive lasts 0 s: Yeadon, .bioMod), else empty:
  /// a designed dive file refers to it.
  std::string body_file;
  /// A preset's own technique (design::OneArmTechnique, design::HumanTechniqueIn); empty for a
  /// file.
  design::Technique preset;
};

/// The body named `name`: "one_arm_diver", "human" (its technique in the somersault shape
/// `position`) or a dive or body file (LoadBody). `move_time` (s) is the preset technique's.
DesignBody LoadDesignBody(const std::string& name, design::BodyPosition position, double move_time);

/// The technique on `body` (design::ComposeTechnique): given `moves` replace a preset's
/// technique; on a file's body the coordinates they do not name hold the take-off angles.
design::Technique TechniqueOn(const DesignBody& body, const std::vector<design::ShapeChange>& moves,
                              double move_time, Profile profile);

/// --code parsed with --direction ("forward", "back", or empty: a FIG code's own default);
/// BadInput with the parser's message.
design::DiveCode ParseCode(const std::string& code, const std::string& direction);

/// " --name 'NAME'" for a header's command (the name in single quotes for a POSIX shell, a quote
/// inside it as '\''), or "" for no name.
std::string NameOption(const std::string& name);

}  // namespace salto::cli
