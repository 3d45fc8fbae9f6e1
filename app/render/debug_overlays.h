// The debug overlays, drawn over the frame after the scene ([debug] in the preset): normal lines, the
// light markers, the gizmos (axes, light lines: render/gizmos.h), the selection outline and the
// observer's inset. They own their meshes and line buffers; the programs are the renderer's cache's.
#pragma once

#include <functional>
#include <memory>

#include "render/frame_input.h"
#include "render/gizmos.h"
#include "render/gpu_mesh.h"
#include "render/pass_context.h"
#include "scene/scene.h"

namespace sp {

class DebugOverlays {
public:
    using ProgramFor = std::function<const CachedProgram*(const ProgramVariant&)>;
    // Builds the programs of the views the scene turns on (through `program`, which reports their errors)
    // and the light markers' mesh.
    void prepare(const Scene& scene, const ProgramFor& program);

    // Draws every overlay the scene and frame ask for, in this order: normal lines, light markers, gizmos,
    // the outline of frame.selected_object, the observer's inset (which draws the scene again through
    // `draw_scene`, without an inset of its own). Returns the draw calls of the normal lines.
    using DrawScene = std::function<void(const Scene&, const FrameInput&)>;
    int draw(const Scene& scene, const FrameInput& frame, const PassContext& context, const DrawScene& draw_scene);

    // A sphere at each light, its colour brought into [0, 1] by its largest channel (dark grey when
    // disabled), about the same size on screen however far. With `id_program` (picking) each writes its
    // ID, 0x10000 + the light's index + 1; else the unlit program draws them.
    void drawLightMarkers(const Scene& scene, const FrameInput& frame, ProgramCache& programs,
                          const CachedProgram* id_program) const;

private:
    int drawNormalLines(const Scene& scene, const FrameInput& frame, const PassContext& context) const;
    void drawGizmos(const Scene& scene, const FrameInput& frame, ProgramCache& programs);
    void drawOutline(const Scene& scene, size_t object, const FrameInput& frame, const PassContext& context) const;
    void drawObserver(const Scene& scene, const FrameInput& frame, ProgramCache& programs, const DrawScene& draw_scene);

    std::unique_ptr<GpuMesh> marker_mesh_;  // the light markers' sphere
    GizmoRenderer gizmos_;
    bool in_observer_ = false;  // drawing the observer's inset (which has no inset of its own)
};

}  // namespace sp
