// Picking: the object or light marker under a pixel (a click in the window), from an ID buffer of the
// frame drawn at that one pixel. The ID target is kept between clicks and remade when the frame's size
// changes.
#pragma once

#include <optional>

#include "gl/gl_objects.h"
#include "render/debug_overlays.h"
#include "render/frame_input.h"
#include "render/pass_context.h"
#include "scene/scene.h"

namespace sp {

// What a click hit: an object or a light marker, or nothing (-1).
struct PickResult {
    int object = -1;
    int light = -1;
};

class Picker {
public:
    // (x, y) counted from the bottom-left of the frame. Restores the caller's framebuffer and viewport.
    PickResult pick(const Scene& scene, const FrameInput& frame, int x, int y, const PassContext& context,
                    const DebugOverlays& overlays);

private:
    void ensureTarget(int width, int height);

    struct Target {
        int width = 0, height = 0;
        gl::Renderbuffer ids, depth;  // R32UI and DEPTH24
        gl::Framebuffer fbo;
    };
    std::optional<Target> target_;
};

}  // namespace sp
