// The command line: every option with its default, the exit codes and
// examples in --help, --version, the nearest option for a typo, and the
// choice between the two front ends (window, headless) and the grader.
#pragma once

#include <variant>

#include "cli/run_mode.h"

namespace sp {

// The options as given (CommandLine), or the exit code when parsing ends the run (--help: 0, an unknown
// option or a bad value: 2, with the message printed). Nothing is resolved or run.
std::variant<CommandLine, int> parseCommandLine(int argc, char** argv);

// Parses, resolves (cli/run_mode.h) and runs what the command line asks for; the exit code.
int runCommandLine(int argc, char** argv);

}  // namespace sp
