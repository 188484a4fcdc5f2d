// libFuzzer target: the argument parsing of the salto command (docs/robustness.md).
//
// The input is split at newlines and NUL bytes into argv, and parsed by the command's own
// parser: salto::cli::BuildApp (apps/app.hpp) on a fresh CLI::App per input, the very code the
// salto executable runs. Parsing may only succeed or throw a CLI::ParseError (--help and
// --version included). What it lets through must be what the commands then rely on: exactly one
// subcommand, and the checked numbers (--rtol, --samples) in their ranges. The commands are not
// run, as they read and write files, except `top`, which reads and writes none: it may only
// print finite closed forms or throw BadInput (any other exception, a NaN or infinite energy, a
// crash or a sanitizer report is a bug).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app.hpp"
#include "salto/simulate.hpp"

namespace {

using salto::cli::Command;

[[noreturn]] void Bug(const char* what, const std::string& detail) {
  std::fprintf(stderr, "command_line_fuzzer: %s\n%s\n", what, detail.c_str());
  std::abort();
}

std::vector<std::string> SplitArguments(const uint8_t* data, size_t size) {
  std::vector<std::string> args{"salto"};
  std::string arg;
  for (size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\n' || c == '\0') {
      args.push_back(arg);
      arg.clear();
    } else {
      arg += c;
    }
  }
  if (!arg.empty()) args.push_back(arg);
  return args;
}

// A checked number of a subcommand and the range its check guarantees.
struct Ranged {
  const char* subcommand;
  const char* option;
  double lo, hi;
  bool whole;  // an int option
};
constexpr Ranged kRanged[] = {
    {"simulate", "--rtol", 1e-15, 1e-2, false},
    {"simulate", "--samples", 0, 10'000'000, true},
    {"report", "--rtol", 1e-15, 1e-2, false},
    {"report", "--samples", 50, 10'000'000, true},
};

// After a parse that succeeded: every given ranged option is in its range.
void CheckRanges(CLI::App& app, const std::string& line) {
  for (const Ranged& r : kRanged) {
    CLI::App* sub = app.get_subcommand(r.subcommand);
    CLI::Option* opt = sub->get_option_no_throw(r.option);
    if (!opt) Bug("an option of the table is gone from apps/ (update kRanged)", r.option);
    if (!*sub || opt->count() == 0) continue;
    const double x = r.whole ? opt->as<int>() : opt->as<double>();
    if (!(x >= r.lo && x <= r.hi)) Bug("a checked option is out of range after parsing", line);
  }
  CLI::App* simulate = app.get_subcommand("simulate");
  if (*simulate) {
    // what Simulate checks once more (SimulateOptions::IsValid)
    salto::SimulateOptions o;
    if (simulate->count("--rtol")) o.rtol = simulate->get_option("--rtol")->as<double>();
    if (simulate->count("--samples")) o.samples = simulate->get_option("--samples")->as<int>();
    std::string why;
    if (!o.IsValid(&why)) Bug("--rtol or --samples invalid after parsing", line + why);
  }
}

// Runs `salto top` with its output captured: BadInput or finite closed forms.
void CheckTop(const Command& top, const std::string& line) {
  std::ostringstream out;
  std::streambuf* const cout = std::cout.rdbuf(out.rdbuf());
  int status = -1;
  try {
    status = top.run();
  } catch (const salto::cli::BadInput&) {
    std::cout.rdbuf(cout);
    return;
  } catch (const std::exception& e) {
    std::cout.rdbuf(cout);
    Bug("salto top threw other than BadInput", line + e.what());
  }
  std::cout.rdbuf(cout);
  const std::string text = out.str();
  if (status != salto::cli::kSuccess) Bug("salto top failed without BadInput", line);
  if (top.app->count("--json")) {
    const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
    const auto number = [&](const char* key) {
      return doc.is_object() && doc.contains(key) && doc.at(key).is_number();
    };
    if (!number("energy") || !number("momentum"))
      Bug("salto top printed a null or missing energy or momentum", line + "\n" + text);
  } else {
    const size_t at = text.find("  energy");
    if (at == std::string::npos) Bug("salto top printed no energy", line + "\n" + text);
    const std::string energy = text.substr(at, text.find('\n', at) - at);
    if (energy.find("nan") != std::string::npos || energy.find("inf") != std::string::npos)
      Bug("salto top printed a non-finite energy", line + "\n" + text);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 4096) return 0;  // long command lines add nothing but time
  std::vector<std::string> args = SplitArguments(data, size);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string line = [&] {
    std::string s;
    for (const std::string& a : args) s += "[" + a + "] ";
    return s;
  }();

  CLI::App app;
  std::vector<Command> commands;
  salto::cli::BuildApp(app, &commands);
  try {
    app.parse(static_cast<int>(args.size()), argv.data());
  } catch (const CLI::ParseError&) {
    return 0;  // includes --help and --version
  } catch (const std::exception& e) {
    Bug("parsing threw other than CLI::ParseError", line + e.what());
  }
  const Command* chosen = nullptr;
  for (const Command& c : commands)
    if (*c.app) {
      if (chosen) Bug("two subcommands chosen", line);
      chosen = &c;
    }
  if (!chosen) Bug("a parse without a subcommand", line);
  CheckRanges(app, line);
  if (chosen->app->get_name() == "top") CheckTop(*chosen, line);
  return 0;
}
