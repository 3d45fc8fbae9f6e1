// The command line as data: what the options said (CommandLine, filled by CLI11 in
// command_line.cpp, one function per group of options), and the one pure function that holds
// every rule between options and decides what kind of run it is (resolve). resolve reads no
// file and starts nothing, so unit tests call it directly (tests/unit/run_mode_test.cpp).
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "headless/grader.h"
#include "headless/headless_runner.h"
#include "window/window_app.h"

namespace sp {

// Every option as given, before any rule between them.
struct CommandLine {
    HeadlessOptions headless;  // the options that are fields of the headless run as they stand
    bool headless_flag = false, version = false, gl_info = false, print_reference = false, print_lessons = false;
    bool mesh_info_given = false, timeout_given = false;
    std::vector<std::string> sets, merge, probes, splits;
    std::string shard, split_mode = "split", model_memory = "2G", scene_memory = "1G", shader_dir;
    std::string grade_dir, grade_reference, gradescope;
    double warn = -1.0;  // --warn; negative: the fail threshold
    int frames = 0;
    // The window's own.
    bool no_vsync = false, hide_ui = false, log_reload_timing = false, log_frame_times = false;
    std::string screenshot;
    float ui_scale = 0.0f;
};

enum class RunKind {
    Version,          // --version (with --gl-info: the renderer too)
    MergeReports,     // --merge-reports
    PresetReference,  // --print-preset-reference
    GlInfo,           // --gl-info
    LessonsDoc,       // --print-lessons
    Grade,            // --grade with --reference
    Window,           // the window on a preset
    Inspect,          // headless --probe or --mesh-info of one preset (or a model)
    Single,           // headless: one preset to a PNG, a comparison, a video, --save-preset
    Batch,            // headless: --all, --list, several --preset, or one with --out-dir / --compare-dir / --shard
};

struct RunMode {
    RunKind kind = RunKind::Window;
    HeadlessOptions headless;  // Inspect, Single, Batch, MergeReports (inputs), Version (gl_info)
    WindowAppOptions window;   // Window
    GradeOptions grade;        // Grade
    std::vector<std::string> merge;  // MergeReports
    std::string shader_dir;    // --shader-dir
};

// What is wrong with the options: printed as "playground: MESSAGE", exit 2.
struct UsageError {
    std::string message;
};

// Every rule between options, and the kind of run. Presets keep the names given (the caller finds
// shipped presets by name once the resource folders are known).
std::variant<RunMode, UsageError> resolve(const CommandLine& cl);

}  // namespace sp
