// salto body (what a body is, at take-off or at a time of its dive) and salto export (a body as
// a .bioMod model).
#include <iostream>
#include <memory>

#include "command.hpp"
#include "salto/body_summary.hpp"
#include "salto/io/biomod.hpp"
#include "salto/io/body_report.hpp"
#include "salto/io/dive_file.hpp"

namespace salto::cli {
namespace {

struct BodyArgs {
  std::string file;
  bool json = false;
  double at = -1;  // s; negative: take-off
};

int RunBody(const BodyArgs& a) {
  std::vector<std::string> notes;
  const Dive dive = io::LoadBodyFile(a.file, &notes);
  const double t = a.at < 0 ? 0 : a.at;
  if (a.at > 0 && !(a.at <= dive.duration))
    throw BadInput(dive.duration > 0
                       ? "--at: found " + std::to_string(a.at) + " s; the flight lasts " +
                             std::to_string(dive.duration) + " s"
                       : "--at: '" + a.file + "' is a body without a dive: it has no time but 0");
  Eigen::VectorXd q(dive.body.num_coordinates()), qdot(dive.body.num_coordinates());
  dive.motion.Evaluate(t, q.data(), qdot.data());
  const BodySummary s = SummariseBody(dive.body, q);
  if (a.json) {
    std::cout << io::BodyJson(dive.body, s, t, q, notes);
  } else {
    for (const std::string& n : notes) std::cerr << "salto: note: " << n << "\n";
    std::cout << io::BodyTable(dive.body, s, t);
  }
  return kSuccess;
}

struct ExportArgs {
  std::string file, biomod;
};

int RunExport(const ExportArgs& a) {
  const Dive dive = LoadBody(a.file);
  WriteWhole(a.biomod, io::BiomodText(dive.body, dive.name));
  return kSuccess;
}

}  // namespace

void RegisterBody(CLI::App& app, std::vector<Command>* commands) {
  auto body_args = std::make_shared<BodyArgs>();
  CLI::App* body = app.add_subcommand(
      "body", "what a body is: its segments, mass, centre of mass, inertia and principal axes");
  body->add_option("FILE", body_args->file,
                   "a dive file (YAML), a .bioMod model or a Yeadon measurement file")
      ->required();
  body->add_flag("--json", body_args->json,
                 "print JSON (keys mass, com, inertia, principal_moments, principal_axes, "
                 "segments)");
  body->add_option("--at", body_args->at, "the shape at this time of the dive, s (default 0)")
      ->check(NumberIn(0, 1e4));
  commands->push_back({body, [body_args] { return RunBody(*body_args); }});

  auto export_args = std::make_shared<ExportArgs>();
  CLI::App* exp = app.add_subcommand("export", "write a body in another format (.bioMod)");
  exp->add_option("FILE", export_args->file,
                  "a dive file (YAML), a .bioMod model or a Yeadon measurement file")
      ->required();
  exp->add_option("--biomod", export_args->biomod, "write the body as a .bioMod model here")
      ->required();
  commands->push_back({exp, [export_args] { return RunExport(*export_args); }});
}

}  // namespace salto::cli
