// The whole salto command line as a library (the target salto_app): the parser with every
// subcommand, and the run that maps results and errors to exit statuses (docs/cli.md). The
// salto executable (apps/main.cpp) only calls RunApp; the command-line fuzzer
// (fuzz/command_line_fuzzer.cpp) calls BuildApp and parses.
#pragma once

#include <CLI/CLI.hpp>
#include <vector>

#include "command.hpp"

namespace salto::cli {

/// Makes `app` the salto command: its name, description and --version flag, exactly one
/// subcommand required, and every subcommand registered (simulate, expand, top, design, scan,
/// report, ...), each appended to `commands` with what it runs. `app` must be fresh (no
/// options or subcommands yet). Parsing fills the commands' arguments; nothing runs until a
/// command's `run` is called, and nothing is read or written before.
void BuildApp(CLI::App& app, std::vector<Command>* commands);

/// The salto command: builds the parser, parses argv, runs the chosen subcommand and returns
/// the exit status: kSuccess, kBadInput (a rejected option or file: one "salto: " message on
/// standard error) or kFailure (a valid input that cannot be computed). --help and --version
/// print on standard output and return kSuccess.
int RunApp(int argc, char** argv);

}  // namespace salto::cli
