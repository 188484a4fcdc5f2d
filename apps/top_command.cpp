// salto top: the rigid Euler top in closed form (include/salto/theory/euler_top.hpp).
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "command.hpp"
#include "salto/theory/euler_top.hpp"

namespace salto::cli {
namespace {

// salto top's inputs are bounded like the dive-file loader's 1e9 (theory::CheckTopInput,
// docs/cli.md): the energy L.J^-1 L / 2 <= 1.5e27 J, l^2 and every product of the closed forms
// stay finite and normal. Before, `--momentum 0,1e308,1e308` overflowed to a null energy.
struct TopArgs {
  std::string inertia, momentum;  // J1,J2,J3 and Lx,Ly,Lz, checked by NumberList
  bool json = false;
};

// The three numbers of a checked option (NumberList let them through).
Eigen::Vector3d Three(const std::string& option, const std::string& text,
                      const std::string& names) {
  std::string problem;
  const std::vector<double> v = ReadNumberList(text, 3, names, &problem);
  if (v.size() != 3) throw BadInput(option + ": " + problem);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

int RunTop(const TopArgs& a) {
  const Eigen::Vector3d J = Three("--inertia", a.inertia, "J1,J2,J3");
  const Eigen::Vector3d L = Three("--momentum", a.momentum, "Lx,Ly,Lz");
  std::string field;
  if (const std::string why = theory::CheckTopInput(J, L, &field); !why.empty())
    throw BadInput("--" + field + ": " + why);
  const theory::EulerTopOrbit o = theory::SolveEulerTop(J, L);
  if (a.json) {
    // non-finite values (a separatrix has no period) become null
    auto num = [](double x) {
      return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
    };
    nlohmann::json doc = {{"energy", num(o.energy)},
                          {"period", num(o.period)},
                          {"solid_angle", num(o.solid_angle)},
                          {"rotation", num(o.rotation)},
                          {"rotation_number", num(o.rotation_number)},
                          {"family", theory::FamilyName(o.family)},
                          {"axis", o.axis},
                          {"steady", o.steady},
                          {"momentum", num(o.l)}};
    std::cout << doc.dump(2) << "\n";
    return kSuccess;
  }
  // an infinite period (and rotation per period) is shown as inf; what the separatrix leaves
  // undefined (the solid angle of L on a saddle) as a word, not nan
  auto shown = [](double x, const char* unit) {
    return std::isnan(x) ? std::string("undefined") : fmt::format("{:.15g}{}", x, unit);
  };
  std::cout << fmt::format(
      "Euler top, J = ({}, {}, {}) kg m^2, |L| = {:.10g} kg m^2/s\n"
      "  orbit            {}{}\n"
      "  energy           {}\n"
      "  period           {}\n"
      "  solid angle      {}\n"
      "  rotation         {}\n"
      "  rotation number  {}\n",
      J[0], J[1], J[2], o.l, theory::FamilyName(o.family),
      o.axis >= 0 ? fmt::format(" (encircles body axis {})", "xyz"[o.axis]) : std::string(),
      shown(o.energy, " J"), shown(o.period, " s"),
      shown(o.solid_angle, " sr (relative to the equator)"),
      shown(o.rotation, " rad about l per period"), shown(o.rotation_number, ""));
  return kSuccess;
}

}  // namespace

void RegisterTop(CLI::App& app, std::vector<Command>* commands) {
  auto args = std::make_shared<TopArgs>();
  CLI::App* top = app.add_subcommand(
      "top", "the rigid Euler top in closed form: period, solid angle, rotation");
  top->add_option("--inertia", args->inertia,
                  "principal moments J1,J2,J3 along body x, y, z (kg m^2, 1e-9 .. 1e9)")
      ->type_name("J1,J2,J3")
      ->check(NumberList(3, "J1,J2,J3"))
      ->required();
  top->add_option("--momentum", args->momentum,
                  "L_B at t = 0: Lx,Ly,Lz (kg m^2/s, each at most 1e9, |L| 0 or at least 1e-9)")
      ->type_name("Lx,Ly,Lz")
      ->check(NumberList(3, "Lx,Ly,Lz"))
      ->required();
  top->add_flag("--json", args->json,
                "print JSON (keys energy, period, solid_angle, rotation, rotation_number)");
  commands->push_back({top, [args] { return RunTop(*args); }});
}

}  // namespace salto::cli
