// The headless front end: presets in, PNGs out, through an EGL context with
// no display; also a test tool (docs/testing.md): comparison with reference
// images, JSON and JUnit reports, sharded batches, frame sequences and video.
// `--save-preset` writes the loaded scene (after --set) with the window's
// writer, atomically; with no --out nothing is rendered. Exit codes: 0 success,
// 1 environment or internal failure, 2 bad input (preset, shader, asset,
// argument, a render past --timeout), 3 a comparison failed its thresholds.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "batch/image_compare.h"
#include "batch/job_list.h"
#include "core/exit_codes.h"
#include "io/model_loader.h"
#include "io/resource_paths.h"
#include "scene/preset.h"

namespace sp {

struct HeadlessOptions {
    std::string preset;        // the first --preset FILE
    std::vector<std::string> presets;  // every --preset (a batch when more than one)
    std::vector<std::string> lists;    // --list FILE ("-": stdin)
    std::string out;           // --out IMAGE.png, "-" for stdout, or a pattern such as frame_%04d.png
    std::string save_preset;   // --save-preset FILE.toml
    std::string all_dir;       // --all DIR
    std::string out_dir;       // --out-dir DIR
    std::optional<Shard> shard;  // --shard I/N
    int width = 0, height = 0; // 0 = from the preset
    // --frames N: N frames from frame 0 (a numbered sequence when --out is a pattern, else the last is
    // written); --frame K: frame K alone. 0 / -1 when not given.
    int frames = 0;
    int frame = -1;
    std::string video;         // --video OUT.mp4 (through ffmpeg)
    // Comparison: --compare REF.png (one preset) or --compare-dir DIR (a batch: DIR/<relative>.png).
    std::string compare, compare_dir;
    std::string diff;          // --diff OUT.png (one preset) or a folder (a batch)
    CompareThresholds thresholds;
    bool update_references = false;
    std::string report;        // --report FILE.json | FILE.xml
    // The command line as given: a batch whose preset hangs the driver goes on in a fresh process with
    // these arguments and --resume-state FILE (the entries so far), from the preset after it.
    std::vector<std::string> argv;
    std::string resume_state;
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
    bool mesh_info_with_image = false;
    std::string mesh_info_source;
    // --probe X,Y: the pixel inspector's JSON of these pixels (image coordinates, origin top-left) on stdout.
    std::vector<std::pair<int, int>> probes;
    // --split KEY=VALUE: the left half as the preset, the right half with these on top, a divider and labels;
    // --split-mode side-by-side: two whole images next to each other instead (twice the width).
    std::vector<Override> split;
    bool side_by_side = false;
    // --no-preset-includes: an #include resolves beside the shader and in the shader folder only.
    bool no_preset_includes = false;
    // --background-only: every object hidden, the background (clear colour, sky) alone.
    bool background_only = false;
};

// Whether the options make a batch: --all, --list, several --preset, or one preset with a batch's
// options (--out-dir, --compare-dir, --shard: a batch of one). The one place that decides it, for the
// command line's rules (cli/run_mode.cpp) and for the run.
bool isBatch(const HeadlessOptions& opt);

// "X,Y" as two non-negative pixel coordinates; nullopt when it is not that.
std::optional<std::pair<int, int>> parsePixel(const std::string& text);

// `dirs`: where shaders/, presets/ and assets/ are (io/resource_paths.h).
int runHeadless(const HeadlessOptions& options, const ResourceDirs& dirs);


// Prints the headless context's API, version and renderer; exit code as above.
int printGlInfo();
// The headless context as --gl-info prints it ("EGL surfaceless, OpenGL 4.5 ... llvmpipe ..."); "" when none.
std::string glRendererName();

}  // namespace sp
