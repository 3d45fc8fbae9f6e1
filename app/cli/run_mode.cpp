#include "cli/run_mode.h"

#include <optional>
#include <stdexcept>

#include "core/program_name.h"
#include "io/model_loader.h"

namespace sp {

namespace {

using Result = std::variant<RunMode, UsageError>;

UsageError usage(const std::string& message) { return {programPrefix() + message}; }

// The values of the options that take text to parse (--set, --shard, --probe, --split,
// --model-memory-limit), into the headless options; the first that is wrong, as a usage error.
std::optional<UsageError> parseValues(const CommandLine& cl, HeadlessOptions& opt) {
    try {
        for (const auto& s : cl.sets) opt.overrides.push_back(parseOverride(s));
    } catch (const PresetError& e) {
        return UsageError{e.what()};
    }
    if (!cl.shard.empty()) {
        opt.shard = parseShard(cl.shard);
        if (!opt.shard)
            return usage("--shard " + cl.shard + ": expected I/N with 0 <= I <= N <= 100000 (at most 100,000 shards), such as --shard 2/8");
    }
    for (const auto& p : cl.probes) {
        const std::optional<std::pair<int, int>> xy = parsePixel(p);
        if (!xy) return usage("--probe " + p + ": expected X,Y in pixels, such as --probe 320,240");
        opt.probes.push_back(*xy);
    }
    try {
        for (const auto& s : cl.splits) opt.split.push_back(parseOverride(s));
    } catch (const PresetError& e) {
        return UsageError{e.what()};
    }
    try {
        opt.model_limits.memory_bytes = parseByteSize(cl.model_memory);
        if (opt.model_limits.memory_bytes < (size_t(16) << 20)) throw std::invalid_argument("at least 16M");
    } catch (const std::exception& e) {
        return usage("--model-memory-limit " + cl.model_memory + ": " + e.what());
    }
    try {
        opt.model_limits.scene_memory_bytes = parseByteSize(cl.scene_memory);
        if (opt.model_limits.scene_memory_bytes < (size_t(16) << 20)) throw std::invalid_argument("at least 16M");
    } catch (const std::exception& e) {
        return usage("--scene-memory-limit " + cl.scene_memory + ": " + e.what());
    }
    return std::nullopt;
}

Result grade(const CommandLine& cl, RunMode mode) {
    if (cl.grade_dir.empty() || cl.grade_reference.empty())
        return usage("--grade STUDENTS_DIR needs --reference PRESET.toml (or a rubric), and the other way round");
    const HeadlessOptions& opt = mode.headless;
    GradeOptions& g = mode.grade;
    g.students = cl.grade_dir;
    g.reference = cl.grade_reference;
    g.out_dir = opt.out_dir.empty() ? "grades" : opt.out_dir;
    g.report = opt.report;
    g.gradescope = cl.gradescope;
    g.thresholds = opt.thresholds;
    g.timeout_seconds = cl.timeout_given ? opt.timeout_seconds : 20.0;
    g.overrides = cl.sets;
    g.width = opt.width;
    g.height = opt.height;
    mode.kind = RunKind::Grade;
    return mode;
}

Result window(const CommandLine& cl, RunMode mode) {
    WindowAppOptions& w = mode.window;
    const HeadlessOptions& opt = mode.headless;
    w.preset = opt.preset;
    w.overrides = opt.overrides;
    w.vsync = !cl.no_vsync;
    w.frames = cl.frames;
    w.screenshot = cl.screenshot;
    w.hide_ui = cl.hide_ui;
    w.log_reload_timing = cl.log_reload_timing;
    w.log_frame_times = cl.log_frame_times;
    w.model_limits = opt.model_limits;
    w.ui_scale = cl.ui_scale;
    mode.kind = RunKind::Window;
    return mode;
}

// The checks of --probe, --split and --mesh-info, which each want one preset.
std::optional<UsageError> inspectionRules(const HeadlessOptions& opt, bool headless) {
    if (!opt.probes.empty() && (opt.preset.empty() || !opt.all_dir.empty() || opt.presets.size() > 1))
        return usage("--probe needs --preset FILE (one preset, not --all)");
    if (!opt.split.empty() && (!headless || opt.preset.empty() || !opt.all_dir.empty() || !opt.probes.empty()))
        return usage("--split needs --headless and one --preset FILE (not --all, not --probe)");
    if (opt.mesh_info && opt.preset.empty() && opt.mesh_info_source.empty())
        return usage("--mesh-info needs --preset FILE or a model file: --mesh-info model.obj");
    return std::nullopt;
}

// A headless render of one preset or a batch: what each needs, and what only the other takes.
Result headlessRun(RunMode mode, bool batch) {
    const HeadlessOptions& opt = mode.headless;
    const std::string needs =
        "--headless needs either --preset FILE with --out IMAGE.png (or --compare REF.png, --video OUT.mp4, "
        "--save-preset FILE.toml), or a batch: --all DIR, --list FILE or several --preset, with --out-dir DIR, "
        "--compare-dir DIR or --report FILE";
    if (!opt.diff.empty() && opt.compare.empty() && opt.compare_dir.empty())
        return usage("--diff needs --compare REF.png (or --compare-dir DIR): it shows what differs from the reference");
    if (opt.update_references && opt.compare.empty() && opt.compare_dir.empty())
        return usage("--update-references needs --compare REF.png or --compare-dir DIR: where the references go");
    if (batch) {
        if (!opt.out.empty()) return usage("--out names one image; a batch writes into --out-dir DIR");
        if (!opt.save_preset.empty() || !opt.compare.empty() || !opt.video.empty())
            return usage("--save-preset, --compare and --video take one --preset, not a batch (a batch compares with "
                         "--compare-dir)");
        if (opt.out_dir.empty() && opt.compare_dir.empty() && opt.report.empty()) return usage(needs);
        mode.kind = RunKind::Batch;
        return mode;
    }
    if (opt.preset.empty() || (opt.out.empty() && opt.save_preset.empty() && opt.compare.empty() && opt.video.empty()))
        return usage(needs);
    mode.kind = RunKind::Single;
    return mode;
}

}  // namespace

std::variant<RunMode, UsageError> resolve(const CommandLine& cl) {
    RunMode mode;
    mode.headless = cl.headless;
    mode.shader_dir = cl.shader_dir;
    HeadlessOptions& opt = mode.headless;
    if (cl.version) {
        mode.kind = RunKind::Version;
        return mode;
    }
    if (cl.warn >= 0.0) opt.thresholds.warn = cl.warn;
    if (!cl.merge.empty()) {
        mode.kind = RunKind::MergeReports;
        mode.merge = cl.merge;
        return mode;
    }
    if (cl.frames > 0) opt.frames = cl.frames;
    if (std::optional<UsageError> e = parseValues(cl, opt)) return *e;
    opt.side_by_side = cl.split_mode == "side-by-side";
    if (cl.print_reference) {
        mode.kind = RunKind::PresetReference;
        return mode;
    }
    if (cl.gl_info) {
        mode.kind = RunKind::GlInfo;
        return mode;
    }
    if (cl.print_lessons) {
        mode.kind = RunKind::LessonsDoc;
        return mode;
    }
    if (!opt.presets.empty()) opt.preset = opt.presets.front();
    if (!cl.grade_dir.empty() || !cl.grade_reference.empty()) return grade(cl, std::move(mode));

    // --probe and --mesh-info are headless reports, whichever front end was asked for.
    opt.mesh_info = cl.mesh_info_given;
    const bool headless = cl.headless_flag || !opt.probes.empty() || opt.mesh_info;
    if (std::optional<UsageError> e = inspectionRules(opt, headless)) return *e;
    opt.mesh_info_with_image = !opt.out.empty();
    const bool batch = isBatch(opt);
    if (!headless) {
        const bool headless_only = !opt.out.empty() || batch || !opt.save_preset.empty() || !opt.compare.empty() ||
                                   !opt.report.empty() || !opt.video.empty() || opt.frame >= 0;
        if (headless_only)
            return usage("--out, --save-preset, --all, --list, --out-dir, --compare, --report, --video and --frame need "
                         "--headless");
        return window(cl, std::move(mode));
    }
    if ((opt.mesh_info || !opt.probes.empty()) && !batch && opt.save_preset.empty()) {
        mode.kind = RunKind::Inspect;
        return mode;
    }
    return headlessRun(std::move(mode), batch);
}

}  // namespace sp
