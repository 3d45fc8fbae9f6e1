// The headless front end: presets in, PNGs out, through an EGL context with
// no display. Exit codes: 0 success, 2 bad input (preset, shader, asset,
// argument), 1 environment or internal failure.
#pragma once

#include <string>
#include <vector>

#include "io/resource_paths.h"
#include "scene/preset.h"

namespace sp {

struct HeadlessOptions {
    std::string preset;        // --preset FILE
    std::string out;           // --out IMAGE.png
    std::string all_dir;       // --all DIR
    std::string out_dir;       // --out-dir DIR
    int width = 0, height = 0; // 0 = from the preset
    int frames = 1;
    std::vector<Override> overrides;
};

enum ExitCode { kExitOk = 0, kExitEnvironment = 1, kExitBadInput = 2 };

// `dirs`: where shaders/, presets/ and assets/ are (io/resource_paths.h).
int runHeadless(const HeadlessOptions& options, const ResourceDirs& dirs);

// Prints the headless context's API, version and renderer; exit code as above.
int printGlInfo();

}  // namespace sp
