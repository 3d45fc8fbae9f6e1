// The window's vertex tracer: V arms it, the next click on the view picks the vertex of the triangle
// under the cursor nearest the click (the largest barycentric coordinate), and the Vertex panel follows
// it through the transformation chain: local -> world (Model) -> eye (View) -> clip (Projection) -> NDC
// (/ w) -> window (the viewport), again whenever the scene, the camera or the size changes. The vertex
// is marked in the view at its window coordinates.
#pragma once

#include <optional>
#include <string>

#include "inspect/fragment_inspector.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace sp {

struct VertexPick {
    size_t object = 0;
    std::string object_label;
    uint32_t index = 0;                   // in the mesh's vertex list
    glm::vec3 local{0.0f};                // object space
    glm::vec3 instance_offset{0.0f};      // the instance's world offset (0 without instancing)
    MatrixChain matrices;
    VertexTrace trace;                    // for the frame last traced
    int frame_width = 1, frame_height = 1;
};

class VertexTool {
public:
    bool armed() const { return armed_; }
    void toggleArmed() { armed_ = !armed_; }
    void clear() { picked_.reset(); }
    // Armed or holding a vertex: its panel is shown. close() forgets the vertex and disarms.
    bool active() const { return armed_ || picked_.has_value(); }
    void close() {
        picked_.reset();
        armed_ = false;
    }
    const std::optional<VertexPick>& picked() const { return picked_; }

    // The click at frame pixel (x, y), origin bottom-left of `frame` (its origin_x already taken off).
    // Returns false when no object is under it (the tool stays armed).
    bool pick(Renderer& renderer, const Scene& scene, const FrameInput& frame, int x, int y);
    // Traces the vertex again for this scene and frame size (CPU only). Returns whether anything changed.
    bool update(const Scene& scene, int frame_width, int frame_height);

private:
    bool armed_ = false;
    std::optional<VertexPick> picked_;
};

}  // namespace sp
