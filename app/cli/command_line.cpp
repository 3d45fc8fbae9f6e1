#include "cli/command_line.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/option_suggestion.h"
#include "cli/run_mode.h"
#include "cli/version_info.h"
#include "core/program_name.h"
#include "headless/grader.h"
#include "headless/headless_runner.h"
#include "headless/lesson_doc.h"
#include "headless/report_merge.h"
#include "scene/schema.h"
#include "window/window_app.h"

namespace sp {

namespace fs = std::filesystem;

namespace {

const char* kFooter = R"(Exit codes:
  0  success (a comparison within its thresholds; a warning still passes)
  1  environment: no EGL/OpenGL, no display, out of memory, a tool such as ffmpeg missing
  2  bad input: a preset, shader, asset or option is wrong (the message names the file,
     line and key), a render ran past --timeout, a reference is missing or of another size
  3  a comparison failed its thresholds (--compare, --compare-dir)

Examples:
  shader-playground --preset default.toml
      open the window on a shipped preset (found by name in the installed presets)
  shader-playground --headless --preset scene.toml --out scene.png --set shading.model=gouraud
      render one preset to a PNG, with a key changed
  shader-playground --headless --all presets --out-dir out --compare-dir refs --diff diffs --report report.xml
      a regression test: compare every preset with its reference, JUnit report for CI
  parallel shader-playground --headless --all presets --out-dir out --shard {}/4 --report r{}.json ::: 1 2 3 4
      four shards of one batch; then: shader-playground --merge-reports r*.json --report all.xml
  shader-playground --grade submissions --reference lab3.toml --out-dir grades
      grade each student's shaders against the reference (grades/<student>/results.json for Gradescope)
  shader-playground --headless --preset turntable.toml --frames 120 --out frame_%04d.png
      an animation as a numbered frame sequence (--video film.mp4 through ffmpeg)

docs/testing.md explains comparisons, thresholds, reports, shards and grading.)";

// Every long option name of the app, for the typo suggestion.
std::vector<std::string> optionNames(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::Option* o : app.get_options())
        for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
    return names;
}

// "--preest: unknown option; did you mean --preset?" for each unexpected argument that looks like one.
bool suggestOptions(const CLI::App& app, int argc, char** argv) {
    const std::vector<std::string> known = optionNames(app);
    bool any = false;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a.rfind("--", 0) != 0 || a.size() < 3) continue;
        const size_t eq = a.find('=');
        if (eq != std::string::npos) a = a.substr(0, eq);
        if (std::find(known.begin(), known.end(), a) != known.end()) continue;
        const std::string near = nearestOption(a, known);
        std::cerr << programPrefix() << a << ": unknown option"
                  << (near.empty() ? "; --help lists them" : "; did you mean " + near + "?") << "\n";
        any = true;
    }
    return any;
}

// A preset named without a folder that is not here: the shipped one of that name (installed or
// in the source tree), so `shader-playground --preset default.toml` works from any folder.
std::string findPreset(const std::string& given, const ResourceDirs& dirs) {
    std::error_code ec;
    if (given.empty() || fs::exists(given, ec)) return given;
    const fs::path p(given);
    if (p.has_parent_path() || dirs.presets.empty()) return given;
    for (const std::string& name : {given, given + ".toml"}) {
        const fs::path shipped = fs::path(dirs.presets) / name;
        if (fs::is_regular_file(shipped, ec)) return shipped.string();
    }
    return given;
}

}  // namespace

namespace {

// The options, one function per group; each fills its part of the CommandLine.
void addInputOptions(CLI::App& app, CommandLine& cl) {
    HeadlessOptions& opt = cl.headless;
    app.add_flag("--version", cl.version, "print the version (and with --gl-info the OpenGL renderer), and exit");
    app.add_flag("--headless", cl.headless_flag, "render without a window (EGL, no display needed)");
    app.add_option("--preset", opt.presets,
                   "the preset (TOML) to open or render; a shipped one by name (default.toml); headless: "
                   "repeatable, a batch")
        ->type_name("FILE.toml")->default_str("");
    app.add_option("--out", opt.out,
                   "headless: the PNG to write; - writes it to stdout; with --frames a pattern such as frame_%04d.png")
        ->type_name("FILE.png");
    app.add_option("--save-preset", opt.save_preset,
                   "headless: write the loaded preset (after --set) to this TOML file; without --out, render nothing")
        ->type_name("FILE.toml");
}

void addBatchOptions(CLI::App& app, CommandLine& cl) {
    HeadlessOptions& opt = cl.headless;
    app.add_option("--all", opt.all_dir, "headless: render every *.toml in this folder and its subfolders")
        ->type_name("DIR");
    app.add_option("--list", opt.lists, "headless: render the presets this file lists, one path a line (- for stdin)")
        ->type_name("FILE")->default_str("");
    app.add_option("--shard", cl.shard,
                   "headless batch: render slice I of N (I/N, I from 1; 0/N is N/N), entries k of the sorted "
                   "list with k mod N = I - 1")
        ->type_name("I/N");
    app.add_option("--out-dir", opt.out_dir,
                   "where a batch writes its PNGs (the relative path of each preset below --all is kept)")
        ->type_name("DIR");
}

void addCompareOptions(CLI::App& app, CommandLine& cl) {
    HeadlessOptions& opt = cl.headless;
    app.add_option("--compare", opt.compare, "headless: compare the render with this reference PNG (exit 3 when it fails)")
        ->type_name("REF.png");
    app.add_option("--compare-dir", opt.compare_dir,
                   "headless batch: compare each render with DIR/<relative path>.png")
        ->type_name("DIR");
    app.add_option("--diff", opt.diff,
                   "with --compare: write the difference image (threshold = mid-grey) to this PNG; with "
                   "--compare-dir: a folder for those of the images that differ")
        ->type_name("OUT.png|DIR");
    app.add_option("--fail", opt.thresholds.fail, "a pixel fails when a channel differs by more than T/255")
        ->check(CLI::Range(0.0, 255.0))
        ->type_name("T");
    app.add_option("--fail-percent", opt.thresholds.fail_percent,
                   "the image fails when more than P% of its pixels fail")
        ->check(CLI::Range(0.0, 100.0))
        ->type_name("P");
    app.add_option("--warn", cl.warn, "a pixel warns when a channel differs by more than T/255 (default: --fail)")
        ->check(CLI::Range(0.0, 255.0))
        ->type_name("T")->default_str("the --fail threshold");
    app.add_option("--warn-percent", opt.thresholds.warn_percent,
                   "a warning (printed, exit 0) when more than P% of the pixels warn")
        ->check(CLI::Range(0.0, 100.0))
        ->type_name("P");
    app.add_flag("--update-references", opt.update_references,
                 "write each render as its reference (--compare FILE, --compare-dir DIR), atomically");
}

void addReportOptions(CLI::App& app, CommandLine& cl) {
    app.add_option("--report", cl.headless.report,
                   "write a report of the run: FILE.json, or FILE.xml as JUnit XML (GitLab, Jenkins, GitHub)")
        ->type_name("FILE.json|.xml");
    app.add_option("--merge-reports", cl.merge,
                   "merge the JSON reports of several runs (shards) into --report FILE (JSON on stdout without), and exit")
        ->type_name("REPORT.json")->default_str("");
    app.add_option("--grade", cl.grade_dir,
                   "grade the students' shaders in this folder (one subfolder each) against --reference")
        ->type_name("DIR");
    app.add_option("--reference", cl.grade_reference,
                   "with --grade: the reference preset, or a rubric TOML of [[tests]] presets with weights")
        ->type_name("FILE.toml");
    app.add_option("--gradescope", cl.gradescope,
                   "with --grade of one submission: also write its Gradescope results.json here")
        ->type_name("FILE.json");
}

void addImageOptions(CLI::App& app, CommandLine& cl) {
    HeadlessOptions& opt = cl.headless;
    app.add_option("--width", opt.width, "image width, overriding output.width")->check(CLI::Range(1, 1 << 20))
        ->type_name("PIXELS")->default_str("");
    app.add_option("--height", opt.height, "image height, overriding output.height")->check(CLI::Range(1, 1 << 20))
        ->type_name("PIXELS")->default_str("");
    app.add_option("--max-output-size", opt.max_output_side, "headless: the widest and tallest image allowed")
        ->check(CLI::Range(1, 1 << 20))
        ->type_name("PIXELS");
    app.add_option("--max-output-samples", opt.max_output_samples,
                   "headless: most samples allowed, width x height x max(1, msaa)")
        ->check(CLI::Range(1ll, 1ll << 40))
        ->type_name("N");
    app.add_option("--timeout", opt.timeout_seconds,
                   "headless: seconds one preset (or one frame) may take to load, render and write; past it, exit 2")
        ->check(CLI::Range(0.01, 86400.0))
        ->type_name("SECONDS");
}

void addAnimationOptions(CLI::App& app, CommandLine& cl) {
    HeadlessOptions& opt = cl.headless;
    app.add_option("--frames", cl.frames,
                   "headless: N frames of the animation (a sequence with an --out pattern, else the last is "
                   "written); window: close after N frames")
        ->check(CLI::Range(1, 100000000))
        ->type_name("N")->default_str("the animation's");
    app.add_option("--frame", opt.frame, "headless: render frame K of the animation alone (t = K / fps)")
        ->check(CLI::Range(0, 100000000))
        ->type_name("K")->default_str("none");
    app.add_option("--video", opt.video, "headless: encode the animation's frames to OUT.mp4 (.mkv, .webm, .gif) with ffmpeg")
        ->type_name("OUT.mp4");
    app.add_option("--set", cl.sets, "override a preset key: --set shading.model=gouraud (repeatable)")
        ->type_name("KEY=VALUE")->default_str("");
    app.add_option("--shader-dir", cl.shader_dir, "read shaders from this folder instead of shaders/")
        ->type_name("DIR");
    app.add_flag("--no-preset-includes", cl.headless.no_preset_includes,
                 "headless: #include looks beside the shader and in the shader folder only, not in the preset's "
                 "folder (how --grade renders a student's files)");
    app.add_flag("--background-only", cl.headless.background_only,
                 "headless: draw the preset with every object hidden: the background alone (what --grade tells a "
                 "render's covered pixels from)");
}

void addWindowOptions(CLI::App& app, CommandLine& cl) {
    app.add_flag("--no-vsync", cl.no_vsync, "window: do not wait for vertical sync (for measuring)");
    app.add_option("--screenshot", cl.screenshot, "window: write the last 3D frame (without the UI) to this PNG on closing")
        ->type_name("FILE.png");
    app.add_flag("--hide-ui", cl.hide_ui, "window: start with the panels hidden (H shows them)");
    app.add_option("--ui-scale", cl.ui_scale,
                   "window: scale the panels and their font (2 for a projector); default: the monitor's content scale")
        ->check(CLI::Range(0.5, 4.0))
        ->type_name("SCALE")->default_str("the monitor's content scale");
    app.add_flag("--log-reload-timing", cl.log_reload_timing,
                 "window: print when each reload was detected, built and first presented (for benchmarks)");
    app.add_flag("--log-frame-times", cl.log_frame_times,
                 "window: on closing, print the median time between frames (from frame 10 on), for benchmarks");
    app.add_option("--model-memory-limit", cl.model_memory,
                   "most memory one model import may take: 512M, 4G, or MiB as a plain number; past it the file is refused")
        ->type_name("SIZE");
    app.add_option("--scene-memory-limit", cl.scene_memory,
                   "most memory one scene's textures and meshes may take, counted before each is read or built "
                   "(512M, 4G, or MiB as a plain number); past it that texture or mesh is refused; default 1G")
        ->type_name("SIZE");
    app.add_option("--model-time-limit", cl.headless.model_limits.seconds,
                   "most seconds one model import may take; past it the file is refused")
        ->check(CLI::Range(0.1, 86400.0))
        ->type_name("SECONDS");
}

void addInspectOptions(CLI::App& app, CommandLine& cl) {
    app.add_option("--mesh-info", cl.headless.mesh_info_source,
                   "headless: print the mesh inspector's figures (counts, bounds, boundary / non-manifold edges, "
                   "degenerate triangles, duplicated positions, what the file gave, load phases) as JSON on stdout, "
                   "for every object of --preset, or for the model file (or built-in) given here")
        ->expected(0, 1)
        ->type_name("[MODEL]")->default_str("");
    app.add_option("--probe", cl.probes,
                   "headless: the pixel inspector at pixel X,Y of the image (origin top-left, as in the PNG): every "
                   "quantity of the fragment there and each formula with its numbers, as a JSON array on stdout, one "
                   "object per probe (repeatable; --out is still written when given; implies --headless)")
        ->type_name("X,Y")->default_str("");
    app.add_option("--split", cl.splits,
                   "headless: render the left half as the preset and the right half with KEY=VALUE on top (repeatable), "
                   "with a divider and a label on each half naming the difference")
        ->type_name("KEY=VALUE")->default_str("");
    app.add_option("--split-mode", cl.split_mode,
                   "with --split: split (one image, two halves) or side-by-side (two whole images, twice the width)")
        ->check(CLI::IsMember({"split", "side-by-side"}))
        ->type_name("MODE");
    app.add_flag("--print-preset-reference", cl.print_reference,
                 "print every preset key (type, default, range, meaning) as Markdown: docs/presets.md holds it, and exit");
    app.add_flag("--print-lessons", cl.print_lessons,
                 "print the lesson path (presets/lessons.txt: each step's preset, title and look_at) as Markdown: "
                 "docs/lessons.md holds it, and exit");
    app.add_flag("--gl-info", cl.gl_info, "print the OpenGL context headless mode gets (EGL), and exit");
    // Internal: a batch restarted after a preset that hung (headless/headless_runner.cpp); not in --help.
    app.add_option("--resume-state", cl.headless.resume_state)->group("");
}

void addAllOptions(CLI::App& app, CommandLine& cl) {
    app.name("shader-playground");
    app.option_defaults()->always_capture_default();
    app.footer(kFooter);
    app.get_formatter()->column_width(34);
    addInputOptions(app, cl);
    addBatchOptions(app, cl);
    addCompareOptions(app, cl);
    addReportOptions(app, cl);
    addImageOptions(app, cl);
    addAnimationOptions(app, cl);
    addWindowOptions(app, cl);
    addInspectOptions(app, cl);
}

// Shipped presets by name, once the resource folders are known.
void findPresets(RunMode& mode, const ResourceDirs& dirs) {
    HeadlessOptions& opt = mode.headless;
    for (std::string& p : opt.presets) p = findPreset(p, dirs);
    if (!opt.presets.empty()) opt.preset = opt.presets.front();
    mode.window.preset = opt.preset;
    if (!mode.grade.reference.empty()) mode.grade.reference = findPreset(mode.grade.reference, dirs);
}

// The runs that need the resource folders.
// --print-lessons: docs/lessons.md from the shipped lesson list (headless/lesson_doc.h).
int printLessons(const ResourceDirs& dirs) {
    try {
        std::cout << lessonsMarkdown((std::filesystem::path(dirs.presets) / "lessons.txt").string());
    } catch (const std::exception& e) {
        std::cerr << programPrefix() << e.what() << "\n";
        return kExitBadInput;
    }
    return std::cout.good() ? kExitOk : kExitEnvironment;
}

int runWithResources(RunMode& mode) {
    ResourceDirs dirs;
    try {
        dirs = findResourceDirs(mode.shader_dir);
    } catch (const std::exception& e) {
        std::cerr << programPrefix() << e.what() << "\n";
        return kExitEnvironment;
    }
    findPresets(mode, dirs);
    switch (mode.kind) {
        case RunKind::Grade: return runGrader(mode.grade, dirs);
        case RunKind::Window: return runWindow(mode.window, dirs);
        case RunKind::LessonsDoc: return printLessons(dirs);
        default: return runHeadless(mode.headless, dirs);
    }
}

}  // namespace

std::variant<CommandLine, int> parseCommandLine(int argc, char** argv) {
    CLI::App app{"Shader Playground: a real-time rendering playground for learning the classic pipeline"};
    CommandLine cl;
    addAllOptions(app, cl);
    for (int i = 0; i < argc; ++i) cl.headless.argv.emplace_back(argv[i]);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ExtrasError& e) {
        if (!suggestOptions(app, argc, argv)) std::cerr << programPrefix() << e.what() << "\n";
        return int(kExitBadInput);
    } catch (const CLI::ParseError& e) {
        std::cerr << programPrefix() << e.what() << "\n";
        return int(kExitBadInput);
    }
    cl.mesh_info_given = app.count("--mesh-info") > 0;
    cl.timeout_given = app.count("--timeout") > 0;
    return cl;
}

namespace {
int runParsed(int argc, char** argv) {
    std::variant<CommandLine, int> parsed = parseCommandLine(argc, argv);
    if (const int* code = std::get_if<int>(&parsed)) return *code;
    std::variant<RunMode, UsageError> resolved = resolve(std::get<CommandLine>(parsed));
    if (const UsageError* e = std::get_if<UsageError>(&resolved)) {
        std::cerr << e->message << "\n";
        return kExitBadInput;
    }
    RunMode& mode = std::get<RunMode>(resolved);
    switch (mode.kind) {
        case RunKind::Version: {
            std::cout << "shader-playground " << versionString() << "\n";
            if (std::get<CommandLine>(parsed).gl_info) {
                const std::string gl = glRendererName();
                std::cout << "OpenGL: " << (gl.empty() ? "no headless context (EGL) on this machine" : gl) << "\n";
            }
            return std::cout.good() ? kExitOk : kExitEnvironment;
        }
        case RunKind::MergeReports: return mergeReports(mode.merge, mode.headless.report);
        case RunKind::PresetReference:
            std::cout << schema::presetReferenceMarkdown();
            return std::cout.good() ? kExitOk : kExitEnvironment;
        case RunKind::GlInfo: return printGlInfo();
        default: return runWithResources(mode);
    }
}
}  // namespace

int runCommandLine(int argc, char** argv) {
    if (argc > 0) setProgramName(argv[0]);
    const int code = runParsed(argc, argv);
    // Whatever went to stdout (JSON, a PNG, the summary) must have arrived: a full disk or a closed pipe
    // is an environment fault, never a silent success.
    std::cout.flush();
    errno = 0;
    if (std::fflush(stdout) != 0 || std::ferror(stdout) || std::cout.fail()) {
        std::cerr << programPrefix() << "cannot write to standard output" << (errno ? std::string(": ") + std::strerror(errno) : "")
                  << "\n";
        return kExitEnvironment;
    }
    return code;
}

}  // namespace sp
