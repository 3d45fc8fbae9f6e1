// playground: the command line, and the choice between the two front ends.
#include <iostream>

#include <CLI/CLI.hpp>

#include "headless/headless_runner.h"
#include "io/model_loader.h"
#include "platform/allocator_tuning.h"
#include "scene/schema.h"
#include "window/window_app.h"

int main(int argc, char** argv) {
    // A model import's child process (io/model_loader.h): nothing of the program starts.
    if (sp::isImportChildInvocation(argc, argv)) return sp::runImportChild(argc, argv);
    // Model imports start this executable afresh instead of forking this process.
    sp::useImportChildProgram("/proc/self/exe");
    // Before any allocation of the driver's: see platform/allocator_tuning.h.
    sp::tuneAllocatorForSoftwareGl();
    CLI::App app{"Shader Playground: a real-time rendering playground for learning the classic pipeline"};
    app.name("playground");
    sp::HeadlessOptions opt;
    bool headless = false;
    std::vector<std::string> sets;
    app.add_flag("--headless", headless, "render without a window (EGL, no display needed)");
    app.add_option("--preset", opt.preset, "the preset (TOML) to render");
    app.add_option("--out", opt.out, "the PNG to write (headless)");
    app.add_option("--save-preset", opt.save_preset,
                   "headless: write the loaded preset (after --set) to this TOML file; without --out, render nothing");
    app.add_option("--all", opt.all_dir, "render every *.toml in this folder (headless)");
    app.add_option("--out-dir", opt.out_dir, "where --all writes its PNGs");
    app.add_option("--width", opt.width, "image width, overriding output.width")->check(CLI::Range(1, 1 << 20));
    app.add_option("--height", opt.height, "image height, overriding output.height")->check(CLI::Range(1, 1 << 20));
    app.add_option("--max-output-size", opt.max_output_side,
                   "headless: the widest and tallest image allowed (default 8192)")
        ->check(CLI::Range(1, 1 << 20));
    app.add_option("--max-output-samples", opt.max_output_samples,
                   "headless: most samples allowed, width x height x max(1, msaa) (default 16777216)")
        ->check(CLI::Range(1ll, 1ll << 40));
    app.add_option("--timeout", opt.timeout_seconds,
                   "headless: seconds one preset may take to load, render and write (default 60); past it, exit 2")
        ->check(CLI::Range(0.01, 86400.0));
    int frames = 0;
    app.add_option("--frames", frames, "headless: render N frames and write the last; window: close after N frames")
        ->check(CLI::Range(1, 100000000));
    app.add_option("--set", sets, "override a preset key: --set shading.model=gouraud (repeatable)");
    std::string shader_dir;
    app.add_option("--shader-dir", shader_dir, "read shaders from this folder instead of shaders/");
    bool no_vsync = false, hide_ui = false;
    std::string screenshot;
    app.add_flag("--no-vsync", no_vsync, "window: do not wait for vertical sync (for measuring)");
    app.add_option("--screenshot", screenshot, "window: write the last 3D frame (without the UI) to this PNG on closing");
    app.add_flag("--hide-ui", hide_ui, "window: start with the panels hidden (H shows them)");
    float ui_scale = 0.0f;
    app.add_option("--ui-scale", ui_scale,
                   "window: scale the panels and their font (2 for a projector); default: the monitor's content scale")
        ->check(CLI::Range(0.5, 4.0));
    bool reload_timing = false;
    app.add_flag("--log-reload-timing", reload_timing,
                 "window: print when each reload was detected, built and first presented (for benchmarks)");
    bool frame_times = false;
    app.add_flag("--log-frame-times", frame_times,
                 "window: on closing, print the median time between frames (from frame 10 on), for benchmarks");
    std::string model_memory = "2G";
    app.add_option("--model-memory-limit", model_memory,
                   "most memory one model import may take: 512M, 4G, or MiB as a plain number (default 2G); past it the file is refused");
    app.add_option("--model-time-limit", opt.model_limits.seconds,
                   "most seconds one model import may take (default 30); past it the file is refused")
        ->check(CLI::Range(0.1, 86400.0));
    app.add_option("--mesh-info", opt.mesh_info_source,
                   "headless: print the mesh inspector's figures (counts, bounds, boundary / non-manifold edges, "
                   "degenerate triangles, duplicated positions, what the file gave, load phases) as JSON on stdout, "
                   "for every object of --preset, or for the model file (or built-in) given here")
        ->expected(0, 1);
    std::vector<std::string> probes;
    app.add_option("--probe", probes,
                   "headless: the pixel inspector at pixel X,Y of the image (origin top-left, as in the PNG): every "
                   "quantity of the fragment there and each formula with its numbers, as a JSON array on stdout, one "
                   "object per probe (repeatable; --out is still written when given; implies --headless)");
    std::vector<std::string> splits;
    app.add_option("--split", splits,
                   "headless: render the left half as the preset and the right half with KEY=VALUE on top (repeatable), "
                   "with a divider and a label on each half naming the difference");
    std::string split_mode = "split";
    app.add_option("--split-mode", split_mode,
                   "with --split: split (one image, two halves; default) or side-by-side (two whole images, twice "
                   "the width)")
        ->check(CLI::IsMember({"split", "side-by-side"}));
    bool reference = false;
    app.add_flag("--print-preset-reference", reference,
                 "print every preset key (type, default, range, meaning) as Markdown: docs/presets.md holds it, and exit");
    bool gl_info = false;
    app.add_flag("--gl-info", gl_info, "print the OpenGL context headless mode gets (EGL), and exit");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "playground: " << e.what() << "\n";
        return sp::kExitBadInput;
    }
    try {
        for (const auto& s : sets) opt.overrides.push_back(sp::parseOverride(s));
    } catch (const sp::PresetError& e) {
        std::cerr << e.what() << "\n";
        return sp::kExitBadInput;
    }
    if (frames > 0) opt.frames = frames;
    for (const auto& p : probes) {
        std::optional<std::pair<int, int>> xy = sp::parsePixel(p);
        if (!xy) {
            std::cerr << "playground: --probe " << p << ": expected X,Y in pixels, such as --probe 320,240\n";
            return sp::kExitBadInput;
        }
        opt.probes.push_back(*xy);
    }
    try {
        for (const auto& s : splits) opt.split.push_back(sp::parseOverride(s));
    } catch (const sp::PresetError& e) {
        std::cerr << e.what() << "\n";
        return sp::kExitBadInput;
    }
    opt.side_by_side = split_mode == "side-by-side";
    if (!opt.split.empty() && (!headless || opt.preset.empty() || !opt.all_dir.empty() || !opt.probes.empty())) {
        std::cerr << "playground: --split needs --headless and one --preset FILE (not --all, not --probe)\n";
        return sp::kExitBadInput;
    }
    if (!opt.probes.empty()) {
        headless = true;
        if (opt.preset.empty() || !opt.all_dir.empty()) {
            std::cerr << "playground: --probe needs --preset FILE (one preset, not --all)\n";
            return sp::kExitBadInput;
        }
    }
    opt.mesh_info = app.count("--mesh-info") > 0;
    if (opt.mesh_info) headless = true;  // a headless report, whichever front end was asked for
    if (opt.mesh_info && opt.preset.empty() && opt.mesh_info_source.empty()) {
        std::cerr << "playground: --mesh-info needs --preset FILE or a model file: --mesh-info model.obj\n";
        return sp::kExitBadInput;
    }
    try {
        opt.model_limits.memory_bytes = sp::parseByteSize(model_memory);
        if (opt.model_limits.memory_bytes < (size_t(16) << 20)) throw std::invalid_argument("at least 16M");
    } catch (const std::exception& e) {
        std::cerr << "playground: --model-memory-limit " << model_memory << ": " << e.what() << "\n";
        return sp::kExitBadInput;
    }
    if (reference) {
        std::cout << sp::schema::presetReferenceMarkdown();
        return std::cout.good() ? sp::kExitOk : sp::kExitEnvironment;
    }
    if (gl_info) return sp::printGlInfo();
    sp::ResourceDirs dirs;
    try {
        dirs = sp::findResourceDirs(shader_dir);
    } catch (const std::exception& e) {
        std::cerr << "playground: " << e.what() << "\n";
        return sp::kExitEnvironment;
    }
    if (!headless) {
        if (!opt.out.empty() || !opt.all_dir.empty() || !opt.out_dir.empty() || !opt.save_preset.empty()) {
            std::cerr << "playground: --out, --save-preset, --all and --out-dir need --headless\n";
            return sp::kExitBadInput;
        }
        sp::WindowAppOptions w;
        w.preset = opt.preset;
        w.overrides = opt.overrides;
        w.vsync = !no_vsync;
        w.frames = frames;
        w.screenshot = screenshot;
        w.hide_ui = hide_ui;
        w.log_reload_timing = reload_timing;
        w.log_frame_times = frame_times;
        w.model_limits = opt.model_limits;
        w.ui_scale = ui_scale;
        return sp::runWindow(w, dirs);
    }
    if (opt.mesh_info && opt.all_dir.empty() && opt.out_dir.empty() && opt.save_preset.empty())
        return sp::runHeadless(opt, dirs);
    if (!opt.probes.empty() && opt.all_dir.empty() && opt.out_dir.empty() && opt.save_preset.empty())
        return sp::runHeadless(opt, dirs);
    const bool single = !opt.preset.empty() || !opt.out.empty();
    const bool all = !opt.all_dir.empty() || !opt.out_dir.empty();
    if (single == all || (single && (opt.preset.empty() || (opt.out.empty() && opt.save_preset.empty()))) ||
        (all && !opt.save_preset.empty()) ||
        (all && (opt.all_dir.empty() || opt.out_dir.empty()))) {
        std::cerr << "playground: --headless needs either --preset FILE with --out IMAGE.png and/or --save-preset "
                     "FILE.toml, or --all DIR --out-dir DIR\n";
        return sp::kExitBadInput;
    }
    return sp::runHeadless(opt, dirs);
}
