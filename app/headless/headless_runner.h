// The headless front end: presets in, PNGs out, through an EGL context with
// no display. `--save-preset` writes the loaded scene (after --set) with the
// window's writer, atomically; with no --out nothing is rendered. Exit codes: 0 success, 2 bad input (preset, shader, asset,
// argument, a render past --timeout), 1 environment or internal failure.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/model_loader.h"
#include "io/resource_paths.h"
#include "scene/preset.h"

namespace sp {

struct HeadlessOptions {
    std::string preset;        // --preset FILE
    std::string out;           // --out IMAGE.png
    std::string save_preset;   // --save-preset FILE.toml
    std::string all_dir;       // --all DIR
    std::string out_dir;       // --out-dir DIR
    int width = 0, height = 0; // 0 = from the preset
    int frames = 1;
    std::vector<Override> overrides;
    ModelImportLimits model_limits;  // --model-memory-limit, --model-time-limit
    // The output budget, checked before anything is allocated: each side at
    // most max_output_side, width x height x max(1, msaa) at most max_output_samples.
    int max_output_side = 8192;            // --max-output-size
    long long max_output_samples = 16ll << 20;  // --max-output-samples (16 Mi)
    double timeout_seconds = 60.0;         // --timeout: one preset's load + render + write
    // --mesh-info [SOURCE]: print the mesh inspector's JSON of every object's mesh (of the preset, or of a
    // scene holding SOURCE, a model file or built-in); with --out it renders too.
    bool mesh_info = false;
    std::string mesh_info_source;
    // --probe X,Y: the pixel inspector's JSON of these pixels (image coordinates, origin top-left) on stdout.
    std::vector<std::pair<int, int>> probes;
    // --split KEY=VALUE: the left half as the preset, the right half with these on top, a divider and labels;
    // --split-mode side-by-side: two whole images next to each other instead (twice the width).
    std::vector<Override> split;
    bool side_by_side = false;
};

// "X,Y" as two non-negative pixel coordinates; nullopt when it is not that.
std::optional<std::pair<int, int>> parsePixel(const std::string& text);

enum ExitCode { kExitOk = 0, kExitEnvironment = 1, kExitBadInput = 2 };

// `dirs`: where shaders/, presets/ and assets/ are (io/resource_paths.h).
int runHeadless(const HeadlessOptions& options, const ResourceDirs& dirs);

// Prints the headless context's API, version and renderer; exit code as above.
int printGlInfo();

}  // namespace sp
