// The window's watchdog for newly built programs (Renderer::enableProgramTrials): before a program
// replaces the last good one it draws a 64x64 test frame, and a fence is waited on for at most the
// limit. A program that does not finish is rejected ("a shader may loop forever"); so is one that
// finishes, but so slowly that a frame of the window's size would take over 10 x the limit (the test
// frame's time x the pixel ratio): llvmpipe ends a runaway loop after 65,535 turns, which can bring a
// 64x64 frame in just under the limit and leave the window minutes a frame. docs/reliability.md says
// what this can and cannot stop on llvmpipe and on a GPU driver.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "render/offscreen_target.h"
#include "scene/scene.h"

namespace sp {

// The trial's second check: a program whose 64x64 test frame finished in `took` seconds, against a
// limit of `limit` seconds, projected to a frame of `frame_pixels` pixels (took x frame_pixels / 4096).
// The rejection message when the test frame took at least a tenth of the limit and the projection is
// over 10 x the limit; nullopt otherwise.
std::optional<std::string> slowTrialRejection(double took, double limit, double frame_pixels);

class ProgramTrial {
public:
    static constexpr int kSize = 64;  // the test frame's width and height

    void enable(double seconds) { seconds_ = seconds; }
    bool enabled() const { return seconds_ > 0.0; }
    double seconds() const { return seconds_; }
    // The scene the test frame stands for (the last prepare()'s), and the last frame's size in pixels.
    void setScene(const Scene& scene) { scene_ = scene; }
    const Scene* scene() const { return scene_ ? &*scene_ : nullptr; }
    void setFramePixels(double pixels) { frame_pixels_ = pixels; }
    double framePixels() const { return frame_pixels_; }

    // Runs `draw` (it draws the test frame, kSize x kSize, with the program on trial) into the trial's
    // own target, restoring the caller's framebuffers and viewport; the rejection, or nullopt.
    std::optional<std::string> run(const std::function<void()>& draw);

private:
    double seconds_ = 0.0;  // 0: no trials (headless has --timeout instead)
    std::optional<Scene> scene_;
    std::unique_ptr<OffscreenTarget> target_;
    double frame_pixels_ = 0.0;
};

}  // namespace sp
