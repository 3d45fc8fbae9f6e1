// The command line: every option with its default, the exit codes and
// examples in --help, --version, the nearest option for a typo, and the
// choice between the two front ends (window, headless) and the grader.
#pragma once

namespace sp {

int runCommandLine(int argc, char** argv);

}  // namespace sp
