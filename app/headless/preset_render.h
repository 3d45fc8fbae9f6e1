// Rendering presets headless, one after another in one GL context: the
// renderer (its compiled program variants, meshes and textures) and the
// offscreen target are kept from one preset to the next, so a batch pays for
// each shader variant, mesh and texture once (bench/batch_bench.sh).
#pragma once

#include <functional>
#include <set>
#include <memory>
#include <stdexcept>
#include <string>

#include "batch/image_compare.h"
#include "headless/headless_runner.h"

namespace sp {

class Renderer;
class OffscreenTarget;

// Bad input found while rendering (a preset, shader or asset problem, an argument out of range):
// the message names the file and line or the option.
struct BadInput : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Which frames of the preset's animation to draw: first..last at the fixed clock
// t = frame / animation.fps; each of them is handed over, or only the last.
// last = kAnimationEnd: up to the preset's own last frame, round(duration x fps) - 1.
struct FrameRange {
    static constexpr int kAnimationEnd = -1;
    int first = 0, last = 0;
    bool every = false;
};

// The preset with the command line's --set, --width and --height on top. Throws PresetError.
Scene loadHeadlessScene(const HeadlessOptions& options, const std::string& preset_path);

class PresetRenderer {
public:
    PresetRenderer(const HeadlessOptions& options, const ResourceDirs& dirs);  // dirs: read at construction
    ~PresetRenderer();

    // Loads the preset (with the options' --set, --width, --height), checks it, draws the frames and
    // hands each wanted one to `emit` (frame number, the preset's animation.fps, image). --mesh-info and --probe print their JSON
    // here. `preset_path` "" with --mesh-info SOURCE: a scene of that one mesh. Throws PresetError and
    // BadInput for bad input, other exceptions for faults of the environment.
    void render(const std::string& preset_path, const FrameRange& frames,
                const std::function<void(int frame, double fps, RgbImage&& image)>& emit);

    // Called after a preset is prepared and before it is drawn, with every file it read (presets, shaders
    // and their includes, models and the files they name, textures): throws BadInput to refuse the render
    // (an output that is one of them).
    using InputCheck = std::function<void(const std::set<std::string>& files_read)>;
    void setInputCheck(InputCheck check) { input_check_ = std::move(check); }

private:
    void checkInputs(const std::string& preset_path) const;
    // The target of the preset's size and samples: the last one while those stay the same.
    OffscreenTarget& targetFor(int width, int height, int msaa, const std::string& preset_path);

    const HeadlessOptions& opt_;
    std::unique_ptr<Renderer> renderer_;
    std::unique_ptr<OffscreenTarget> target_;  // kept while the size and samples stay the same
    int target_w_ = 0, target_h_ = 0, target_samples_ = -1;
    InputCheck input_check_;
};

}  // namespace sp
