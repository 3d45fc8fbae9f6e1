#include "headless/preset_render.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <epoxy/gl.h>

#include "core/atomic_file.h"
#include "headless/inspection_json.h"
#include "headless/mesh_info_json.h"
#include "inspect/fragment_inspector.h"
#include "render/offscreen_target.h"
#include "render/renderer.h"
#include "render/split_frame.h"
#include "scene/animation.h"
#include "ui/offscreen_imgui.h"
#include "ui/split_overlay.h"

namespace sp {

namespace fs = std::filesystem;

namespace {

// The output's size and samples within the budget, before any allocation.
void checkOutputBudget(const HeadlessOptions& opt, const Scene& scene, const PresetLocations& where,
                       const std::string& preset_path) {
    const long long w = scene.output.width, h = scene.output.height, samples = std::max(1, scene.output.msaa);
    auto refuse = [&](const std::string& key, const std::string& given, const std::string& why) {
        throw BadInput(given.empty() ? describeKeyProblem(where, preset_path, key, why) : given + ": " + why);
    };
    if (w > opt.max_output_side)
        refuse("output.width", opt.width > 0 ? "--width " + std::to_string(opt.width) : "",
               "wider than the output limit of " + std::to_string(opt.max_output_side) + " (--max-output-size raises it)");
    if (h > opt.max_output_side)
        refuse("output.height", opt.height > 0 ? "--height " + std::to_string(opt.height) : "",
               "taller than the output limit of " + std::to_string(opt.max_output_side) + " (--max-output-size raises it)");
    if (w * h * samples > opt.max_output_samples)
        throw BadInput(preset_path + ": output " + std::to_string(w) + "x" + std::to_string(h) + " with " +
                       std::to_string(samples) + " sample(s) a pixel is " + std::to_string(w * h * samples) +
                       " samples; the limit is " + std::to_string(opt.max_output_samples) +
                       " (--max-output-samples raises it)");
}

// The preset with the command line's --set, --width and --height on top.
Scene loadScene(const HeadlessOptions& opt, const std::string& preset_path, PresetLocations* where = nullptr,
                const std::vector<Override>& extra = {}) {
    std::vector<Override> overrides = opt.overrides;
    overrides.insert(overrides.end(), extra.begin(), extra.end());
    Scene scene = loadPresetFile(preset_path, overrides, where);
    if (opt.width > 0) scene.output.width = opt.width;
    if (opt.height > 0) scene.output.height = opt.height;
    if (opt.background_only)
        for (SceneObject& o : scene.objects) o.visible = false;
    return scene;
}

// A model load that takes over 1 s is shown on stderr: on a terminal one line updated in place
// ("big.obj: read 45%"), ending "big.obj: loaded in 2.31 s"; elsewhere (a log) only that last line.
class LoadProgressLine {
public:
    explicit LoadProgressLine(bool terminal) : state_(std::make_shared<State>()) { state_->terminal = terminal; }
    void operator()(const std::string& file, LoadPhase phase, float fraction, double seconds) const {
        State& st = *state_;
        const std::string name = fs::path(file).filename().string();
        if (phase == LoadPhase::Done) {
            if (seconds >= 1.0) {
                char line[64];
                std::snprintf(line, sizeof line, "loaded in %.2f s", seconds);
                std::cerr << (st.shown ? "\r\033[K" : "") << name << ": " << line << std::endl;
            }
            st.shown = false;
            return;
        }
        if (!st.terminal || seconds < 1.0 || seconds - st.last < 0.1) return;
        st.last = seconds;
        st.shown = true;
        std::cerr << "\r\033[K" << name << ": " << toString(phase);
        if (fraction >= 0.0f) std::cerr << " " << int(fraction * 100.0f) << "%";
        std::cerr << std::flush;
    }

private:
    struct State {
        bool terminal = false, shown = false;
        double last = -1.0;
    };
    std::shared_ptr<State> state_;
};

// Prints prepare()'s warnings; throws BadInput naming each error's preset key or shader line.
void checkReport(const PrepareReport& report, const PresetLocations& where, const std::string& preset_path) {
    for (const auto& w : report.warnings) std::cerr << attributedWarning(w, preset_path) << "\n";
    if (report.ok()) return;
    std::string msg;
    for (const auto& e : report.asset_errors)
        msg += (msg.empty() ? "" : "\n") + describeKeyProblem(where, preset_path, e.key, e.message);
    for (const auto& d : report.shader_errors) {
        msg += (msg.empty() ? "" : "\n") + d.format();
        if (!d.source_line.empty()) msg += "\n    " + d.source_line;
    }
    throw BadInput(msg);
}

}  // namespace

Scene loadHeadlessScene(const HeadlessOptions& options, const std::string& preset_path) {
    return loadScene(options, preset_path);
}

PresetRenderer::PresetRenderer(const HeadlessOptions& options, const ResourceDirs& dirs)
    : opt_(options), renderer_(std::make_unique<Renderer>(
                         ResourcePaths{dirs.shaders, dirs.assets, !options.no_preset_includes}, options.model_limits)) {
    renderer_->setAnalyzeMeshes(opt_.mesh_info);
    renderer_->setLoadObserver(LoadProgressLine(isatty(STDERR_FILENO) == 1));
}

PresetRenderer::~PresetRenderer() = default;

namespace {

// The right half of a split (--split, else the preset's own [compare], not under --probe, which inspects
// the preset's scene), its scene and where its keys are.
struct SplitScenes {
    std::vector<Override> keys;
    bool side_by_side = false;
    Scene right;
    PresetLocations right_where;
    // Where the right side's keys come from, for its messages: "--split " or "PRESET: [compare] right: ".
    std::string label = "--split ";
    bool on() const { return !keys.empty(); }
    // A message about the right side's keys, which are read as --set's: named as the user wrote them.
    std::string relabel(const std::string& message) const {
        std::string out;
        size_t start = 0;
        while (start <= message.size()) {
            const size_t end = std::min(message.find('\n', start), message.size());
            const std::string line = message.substr(start, end - start);
            out += (start ? "\n" : "") + (line.rfind("--set ", 0) == 0 ? label + line.substr(6) : line);
            start = end + 1;
        }
        return out;
    }
};

SplitScenes loadSplit(const HeadlessOptions& opt, const Scene& scene, const std::string& preset_path) {
    SplitScenes s;
    s.keys = opt.split;
    s.side_by_side = opt.side_by_side;
    if (s.keys.empty() && opt.probes.empty() && !scene.compare.right.empty()) {
        for (const auto& [k, v] : scene.compare.right) s.keys.push_back(Override{k, v});
        s.side_by_side = scene.compare.mode == CompareMode::SideBySide;
        s.label = preset_path + ": [compare] right: ";
    }
    if (!s.on()) return s;
    try {
        s.right = loadScene(opt, preset_path, &s.right_where, s.keys);
    } catch (const PresetError& e) {
        const std::string what = e.what();
        if (what.rfind("--set ", 0) == 0) throw BadInput(s.relabel(what));
        throw;
    }
    return s;
}

// The right side of a split: its assets' errors named by where its keys come from.
void prepareRight(Renderer& renderer, const SplitScenes& split, const std::string& preset_dir,
                  const std::string& preset_path) {
    try {
        checkReport(renderer.prepare(split.right, preset_dir), split.right_where, preset_path);
    } catch (const BadInput& e) {
        throw BadInput(split.relabel(e.what()));
    }
}

void printMeshInfo(const Scene& scene, const Renderer& renderer) {
    std::vector<MeshInfoEntry> entries;
    for (size_t i = 0; i < scene.objects.size(); ++i)
        if (auto info = renderer.meshInfo(i)) entries.push_back({objectLabel(scene.objects[i], i), *info});
    std::cout << meshInfoJson(entries) << std::flush;
}

void checkProbes(const HeadlessOptions& opt, const Scene& scene) {
    for (const auto& [px, py] : opt.probes)
        if (px >= scene.output.width || py >= scene.output.height)
            throw BadInput("--probe " + std::to_string(px) + "," + std::to_string(py) + ": outside the " +
                           std::to_string(scene.output.width) + "x" + std::to_string(scene.output.height) + " image");
}

// --probe: the pixel inspector at each probed pixel of the last frame (its pixels in `rgb`), as JSON on stdout.
void printProbes(const HeadlessOptions& opt, Renderer& renderer, const Scene& scene, const FrameInput& frame,
                 const std::vector<uint8_t>& rgb) {
    std::vector<Inspection> inspections;
    for (const auto& [px, py] : opt.probes) {
        const int gl_y = scene.output.height - 1 - py;  // the PNG's rows run top-down, GL's bottom-up
        const size_t at = (size_t(py) * size_t(scene.output.width) + size_t(px)) * 3;
        std::optional<ProbeSample> sample =
            renderer.probe(scene, frame, px, gl_y, std::array<int, 3>{rgb[at], rgb[at + 1], rgb[at + 2]});
        if (!sample) continue;
        inspections.push_back(inspectFragment(scene, *sample, scene.output.width, scene.output.height));
    }
    std::cout << inspectionsJson(inspections) << std::flush;
}

// A split's divider and labels over the frame: each half names its value of every key that differs.
void drawSplitOverlay(const Scene& scene, const SplitScenes& split, const SplitLayout& layout, int out_width,
                      int width, int height) {
    std::vector<std::pair<std::string, std::string>> left_keys, right_keys;
    for (const Override& o : split.keys) {
        left_keys.emplace_back(o.key, presetValueLabel(scene, o.key, "(default)"));
        right_keys.emplace_back(o.key, presetValueLabel(split.right, o.key, o.value));
    }
    SplitDecorations d;
    d.width = float(out_width);
    d.height = float(height);
    d.divider = split.side_by_side ? -1.0f : float(layout.split_x) / float(width);
    d.left_label = splitLabel(left_keys);
    d.right_label = splitLabel(right_keys);
    glViewport(0, 0, out_width, height);
    OffscreenImGui overlay(std::max(13.0f, std::round(float(height) / 40.0f)));
    overlay.draw(out_width, height, [&](ImDrawList* list, ImFont* font, float size) { drawSplitDecorations(list, d, font, size); });
}

// The frames to draw: up to the animation's last one for FrameRange::kAnimationEnd.
FrameRange framesOf(const FrameRange& wanted, const AnimationSettings& animation, const std::string& preset_path) {
    FrameRange frames = wanted;
    if (frames.last == FrameRange::kAnimationEnd) {
        frames.last = animationFrameCount(animation) - 1;
        if (frames.last < frames.first)
            throw BadInput(preset_path + ": a frame sequence needs --frames N or an [animation] with a duration");
    }
    return frames;
}

}  // namespace

OffscreenTarget& PresetRenderer::targetFor(int width, int height, int msaa, const std::string& preset_path) {
    if (!target_ || target_w_ != width || target_h_ != height || target_samples_ != msaa) {
        target_.reset();
        target_ = std::make_unique<OffscreenTarget>(width, height, msaa);
        target_w_ = width;
        target_h_ = height;
        target_samples_ = msaa;
    }
    if (msaa && target_->samples() != msaa)
        std::cerr << preset_path << ": warning: output.msaa " << msaa << " exceeds this driver's "
                  << "maximum; using " << target_->samples() << "\n";
    return *target_;
}

void PresetRenderer::checkInputs(const std::string& preset_path) const {
    if (!input_check_) return;
    std::set<std::string> read = renderer_->watchedFiles();
    if (!preset_path.empty()) read.insert(preset_path);
    input_check_(read);
}

void PresetRenderer::render(const std::string& preset_path, const FrameRange& wanted,
                            const std::function<void(int frame, double fps, RgbImage&& image)>& emit) {
    const HeadlessOptions& opt = opt_;
    Renderer& renderer = *renderer_;
    PresetLocations where;
    Scene scene;
    // --mesh-info SOURCE without a preset: a scene of that one mesh, its path relative to here.
    const bool bare = preset_path.empty() && !opt.mesh_info_source.empty();
    if (bare) scene.objects.front().mesh.source = opt.mesh_info_source;
    else scene = loadScene(opt, preset_path, &where);
    SplitScenes split = loadSplit(opt, scene, preset_path);
    Scene both = scene;  // the output's budget: side by side is twice as wide
    if (split.on() && split.side_by_side) both.output.width *= 2;
    checkOutputBudget(opt, both, where, preset_path);
    // The preset's absolute folder anchors its relative paths, however the preset path was written
    // ("x.toml", "./x.toml", "../presets/x.toml").
    const std::string preset_dir = bare ? fs::current_path().string() : presetFolder(preset_path);
    checkReport(renderer.prepare(scene, preset_dir), where, preset_path);
    if (opt.mesh_info) {
        printMeshInfo(scene, renderer);
        if (!opt.mesh_info_with_image) return;
    }
    checkProbes(opt, scene);
    const int width = scene.output.width, height = scene.output.height;
    const int out_width = split.on() && split.side_by_side ? 2 * width : width;
    if (split.on()) prepareRight(renderer, split, preset_dir, preset_path);
    checkInputs(preset_path);
    OffscreenTarget& target = targetFor(out_width, height, scene.output.msaa, preset_path);
    FrameInput frame{width, height, 0.0, 0};
    // Side by side, the two images share an area twice as wide.
    CompareSettings compare = scene.compare;
    compare.mode = split.side_by_side ? CompareMode::SideBySide : CompareMode::Split;
    FrameInput whole = frame;
    whole.width = out_width;
    SplitLayout layout = splitLayout(compare, whole);
    // The frame as the PNG stores it: with a split's divider and labels drawn over it, GL errors checked.
    auto readFrame = [&]() {
        if (split.on()) {
            target.bind();
            drawSplitOverlay(scene, split, layout, out_width, width, height);
        }
        GLenum err = glGetError();
        if (err != GL_NO_ERROR) throw std::runtime_error("OpenGL error 0x" + std::to_string(err) + " while rendering");
        return RgbImage{out_width, height, target.readRgb()};
    };
    const Scene base = scene, base_right = split.right;
    const FrameRange frames = framesOf(wanted, base.animation, preset_path);
    const double fps = base.animation.fps;
    for (int i = frames.first; i <= frames.last; ++i) {
        // A fixed clock: frame i is at t = i / fps, so the same preset gives the same pixels every run,
        // and frame K is the same drawn alone or in a sequence.
        const double t = animationTime(base.animation, i);
        frame.frame_index = uint64_t(i);
        frame.time_seconds = shaderTime(base.animation, t);
        if (base.animation.duration > 0.0f) {
            scene = animatedScene(base, t);
            if (split.on()) split.right = animatedScene(base_right, t);
        }
        target.bind();
        if (!split.on()) {
            renderer.draw(scene, frame);
        } else {
            // Each half drawn by its own scene: scissored halves of one view, or two views side by side.
            layout.left.frame_index = layout.right.frame_index = frame.frame_index;
            layout.left.time_seconds = layout.right.time_seconds = frame.time_seconds;
            drawSplit(renderer, scene, split.right, preset_dir, layout);
        }
        if (i < frames.last && !frames.every) {
            // Submit the frame as a swap would; the readback of the last waits for it.
            glFlush();
            continue;
        }
        if (i < frames.last) emit(i, fps, readFrame());
    }
    std::vector<uint8_t> rgb = readFrame().rgb;
    if (!opt.probes.empty()) printProbes(opt, renderer, scene, frame, rgb);
    emit(frames.last, fps, RgbImage{out_width, height, std::move(rgb)});
}
}  // namespace sp
