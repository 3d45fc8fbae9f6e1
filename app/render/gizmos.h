// Gizmos: what the view shows that is not the scene, to see where things are.
//  - the world axes ([debug] axes): x red, y green, z blue from the origin, 2 units long;
//  - a line from each enabled light to the selected object ([debug] light_lines), in the light's colour;
//  - the observer ([debug] observer): an inset with the scene seen by a second camera, beside and above the
//    main one, and the main camera's frustum in it (near plane, far plane or where it is cut, the edges).
// Lines are world-space segments drawn twice: depth-tested at full strength, then through surfaces at 30%,
// so a gizmo inside an object still shows where it is. The line lists are plain functions (tested alone).
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "gl/gl_objects.h"
#include "render/program_cache.h"
#include "scene/scene.h"

namespace sp {

struct GizmoLine {
    glm::vec3 a{0.0f}, b{0.0f};
    glm::vec3 color{1.0f};
};

inline constexpr float kAxisLength = 2.0f;

std::vector<GizmoLine> axisLines();
// From each enabled light to object `object`'s origin (its translate), in the light's colour brought
// into [0, 1] by its largest channel. None when there is no such object.
std::vector<GizmoLine> lightLines(const Scene& scene, int object);

// The main camera's frustum, for a frame of aspect `aspect`: the near rectangle (yellow), the far one
// (orange) at min(far, kObserverFarCut x the camera's distance to its target), dashed when cut, the
// four edges from near to far (white), the line of sight (grey), and the camera itself as a cyan pyramid
// from the eye to a cross-section at a tenth of its distance to the target (the near plane is usually too
// small to see).
inline constexpr float kObserverFarCut = 1.6f;
std::vector<GizmoLine> frustumLines(const CameraSettings& camera, float aspect);

// The observer's camera: a perspective camera looking at the middle of the shown frustum from the main
// camera's right and above it, far enough back to hold the frustum and the target.
CameraSettings observerCamera(const CameraSettings& main, float aspect);

// The observer inset in a frame: two fifths of its width and height at the bottom right, 8 pixels in, as a
// GL rectangle (origin bottom-left); large enough at projector distance for the frustum's planes to read.
struct InsetRect {
    int x = 0, y = 0, width = 0, height = 0;
    bool contains(int px, int py) const { return px >= x && py >= y && px < x + width && py < y + height; }
};
InsetRect observerInset(int origin_x, int origin_y, int width, int height);

// The gizmos' line width for a frame `frame_height` pixels tall: 2 pixels up to 810 rows, then one more
// every 540 (a 4K frame 4), within what the driver draws (GL_ALIASED_LINE_WIDTH_RANGE); 1-pixel lines
// vanish on a projector.
float gizmoLineWidth(int frame_height);

class GizmoRenderer {
public:
    // Draws the lines with the gizmo program (shaders/gizmo.*) through `view_projection`.
    // `width`: the lines' width in pixels (gizmoLineWidth).
    void draw(const CachedProgram& program, const std::vector<GizmoLine>& lines, const glm::mat4& view_projection,
              float width = 2.0f);

private:
    gl::Buffer buffer_;
    gl::VertexArray vao_;
};

}  // namespace sp
