#include "window/mouse_input.h"

#include <algorithm>
#include <cmath>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "geometry/orbit_camera.h"

namespace sp {

MouseInput::MouseInput(GlfwWindow& window) : window_(window) { window_.cursorPosition(last_x_, last_y_); }

MouseFrame MouseInput::update(WindowState& s, const InputEvents& input, bool over_ui) {
    // From the button events: a quick click starts and ends between two frames.
    MouseFrame m;
    for (const MouseButtonEvent& b : input.mouse_buttons) {
        if (b.pressed) {
            // A drag moves the camera by the motion since the press, not by where the cursor was before.
            last_x_ = b.x;
            last_y_ = b.y;
        }
        if (b.button != GLFW_MOUSE_BUTTON_LEFT) continue;
        if (b.pressed && s.right && s.scene.compare.mode == CompareMode::Split && !over_ui &&
            std::fabs(b.x - (double(s.view_x) + double(s.scene.compare.divider) * double(s.view_w)) / double(s.fb_scale)) <= 6.0) {
            s.divider_drag = true;  // a press on the divider drags it, it neither orbits nor picks
            continue;
        }
        if (!b.pressed && s.divider_drag) {
            // Released: the divider stays where the button came up (a quick drag ends within one frame).
            if (s.view_w > 0) s.scene.compare.divider = std::clamp((float(b.x) * s.fb_scale - float(s.view_x)) / float(s.view_w), 0.05f, 0.95f);
            s.divider_drag = false;
            s.dirty = true;
            continue;
        }
        if (b.pressed) {
            s.click = {!over_ui, b.x, b.y};
        } else if (s.click.down) {
            s.click.down = false;
            if (std::fabs(b.x - s.click.x) <= 3.0 && std::fabs(b.y - s.click.y) <= 3.0) m.clicked = true;
        }
    }
    window_.cursorPosition(m.x, m.y);
    m.dx = float(m.x - last_x_);
    m.dy = float(m.y - last_y_);
    last_x_ = m.x;
    last_y_ = m.y;
    int fb_w = 0, fb_h = 0;
    window_.framebufferSize(fb_w, fb_h);
    const float scale = window_.framebufferScale();
    if (s.divider_drag && s.view_w > 0) {
        s.scene.compare.divider = std::clamp((float(m.x) * scale - float(s.view_x)) / float(s.view_w), 0.05f, 0.95f);
        s.dirty = true;
    } else if (!over_ui) {
        if (window_.mouseButtonDown(GLFW_MOUSE_BUTTON_LEFT) && (m.dx || m.dy)) {
            orbitCamera(s.scene.camera, m.dx, m.dy);
            s.dirty = true;
        } else if ((window_.mouseButtonDown(GLFW_MOUSE_BUTTON_RIGHT) || window_.mouseButtonDown(GLFW_MOUSE_BUTTON_MIDDLE)) &&
                   (m.dx || m.dy)) {
            panCamera(s.scene.camera, m.dx * scale, m.dy * scale, float(fb_h));
            s.dirty = true;
        }
        if (input.scroll != 0.0) {
            zoomCamera(s.scene.camera, float(input.scroll));
            s.dirty = true;
        }
    }
    s.fb_w = fb_w;
    s.fb_h = fb_h;
    s.fb_scale = scale;
    return m;
}

bool handleViewClick(WindowState& s, Renderer& renderer, const FrameInput& frame) {
    // Framebuffer pixels, counted from the bottom; where the button was pressed.
    const int px = int(s.click.x * s.fb_scale), py = frame.height - 1 - int(s.click.y * s.fb_scale);  // the framebuffer's
    if (s.vertex.armed()) {
        // An armed vertex tracer takes the click: the nearest vertex of the triangle under it.
        if (s.dirty) renderer.prepare(s.scene, presetDir(s));
        if (px < frame.origin_x) return false;
        FrameInput local = frame;
        local.origin_x = 0;
        s.vertex.pick(renderer, viewScene(s), local, px - frame.origin_x, py);
        return true;
    }
    if (s.inspector.armed()) {
        // An armed inspector takes the click: the probe is pinned there instead of a selection.
        s.inspector.pin(px, py);
        return true;
    }
    if (s.dirty) renderer.prepare(s.scene, presetDir(s));
    if (px < frame.origin_x) return false;  // on the docked column
    FrameInput local = frame;
    local.origin_x = 0;
    PickResult hit = renderer.pick(viewScene(s), local, px - frame.origin_x, py);
    if (hit.light >= 0) {
        s.selected_light = hit.light;
    } else if (hit.object >= 0) {
        s.selected = hit.object;
        s.selected_light = -1;
        s.outline = true;
        s.dirty = true;  // the Stats panel shows the selected object's counts, filled after prepare()
    } else {
        s.outline = false;  // a click on the background hides the outline; the panels keep their object
    }
    s.textures_generation = ~0ull;
    return true;
}

}  // namespace sp
