// --rtol, --integrator and --integrate-rigid, shared by the commands that simulate
// (apps/command.hpp). The names come from the library's table (salto::Integrators()), so a new
// integrator needs no edit here.
#include <fmt/format.h>

#include <string>
#include <vector>

#include "command.hpp"
#include "salto/simulate.hpp"

namespace salto::cli {

void AddIntegratorOptions(CLI::App* command, double* rtol, std::string* integrator,
                          bool* integrate_rigid) {
  const SimulateOptions defaults;
  *rtol = defaults.rtol;
  *integrator = IntegratorName(defaults.integrator);
  command
      ->add_option("--rtol", *rtol,
                   fmt::format("local error tolerance of the integrator (1e-15 .. 1e-2, "
                               "default {:g})",
                               defaults.rtol))
      ->check(NumberIn(1e-15, 1e-2));
  // the help lists every name with what it is and marks the default
  std::vector<std::string> names;
  std::string help = "the integrator:";
  for (const IntegratorInfo& i : Integrators()) {
    help += fmt::format("{} {} ({}{})", names.empty() ? "" : ",", i.name, i.description,
                        i.integrator == defaults.integrator ? ", the default" : "");
    names.emplace_back(i.name);
  }
  command->add_option("--integrator", *integrator, help)->check(CLI::IsMember(names));
  *integrate_rigid = !defaults.closed_form_rigid;
  command->add_flag("--integrate-rigid", *integrate_rigid,
                    "integrate the stages without moves too, instead of solving them in closed "
                    "form (Jacobi's elliptic functions)");
}

}  // namespace salto::cli
