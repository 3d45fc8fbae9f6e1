// The program's exit codes, shared by both front ends and the command line (docs/testing.md):
// 0 ok, 1 the environment (no EGL/GL, no display, a tool missing), 2 bad input (a preset,
// shader, asset or option), 3 a comparison failed its thresholds. In core/ because the
// window, headless mode and the command line all return them and none may depend on another.
#pragma once

namespace sp {

enum ExitCode { kExitOk = 0, kExitEnvironment = 1, kExitBadInput = 2, kExitCompareFailed = 3 };

}  // namespace sp
