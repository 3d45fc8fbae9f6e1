// The window's pixel inspector: I arms it, the next click on the view pins a
// probe there, and while pinned the probe is taken again whenever the scene,
// the camera or the frame size changes (Renderer::probe after the frame is
// drawn, with the frame's own pixel beside it). A probe pinned on a surface
// follows its surface point when the view changes place or shape (docked,
// undocked, resized, split): the world point is projected again into the new
// frame and the pin moves there. Its state is its own; the panel
// (ui/inspector_panel.h) shows it.
#pragma once

#include <optional>
#include <utility>

#include "inspect/fragment_inspector.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace sp {

class InspectorTool {
public:
    bool armed() const { return armed_; }
    void toggleArmed() { armed_ = !armed_; }
    void arm() { armed_ = true; }
    // Pins the probe at framebuffer pixel (x, y), counted from the bottom-left.
    void pin(int x, int y);
    void unpin();
    // Armed or pinned: its panel is shown. close() unpins and disarms (the panel's close button).
    bool active() const { return armed_ || pinned_; }
    void close() {
        unpin();
        armed_ = false;
    }
    std::optional<std::pair<int, int>> pinned() const { return pinned_; }
    const std::optional<Inspection>& result() const { return result_; }

    // After the frame is drawn and presented to the default framebuffer's back buffer: probes again if
    // anything it shows may have changed. Returns whether the result changed.
    bool update(Renderer& renderer, const Scene& scene, const FrameInput& frame);

private:
    bool armed_ = false;
    std::optional<std::pair<int, int>> pinned_;
    std::optional<Inspection> result_;
    std::optional<Scene> probed_scene_;  // what result_ was taken of
    int probed_w_ = 0, probed_h_ = 0, probed_origin_x_ = 0;
    std::optional<glm::vec3> anchor_;  // the surface point probed (world space); none on the background
    // The anchor's pixel in `frame` (bottom-left origin), when it is in front of the camera and inside.
    std::optional<std::pair<int, int>> reprojected(const Scene& scene, const FrameInput& frame) const;
    bool stale_ = false;
};

}  // namespace sp
