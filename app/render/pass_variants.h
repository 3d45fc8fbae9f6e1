// The programs of the renderer's own passes (picking, normal lines, gizmos, the skybox, light markers and
// the outline): shared by the files the passes are in (renderer.cpp, debug_overlays.cpp, picker.cpp).
#pragma once

#include "render/program_cache.h"

namespace sp {

// A program that lights nothing: the ID buffer's (mesh.vert and id.frag) and [debug] normal_lines'
// (mesh.vert, normal_lines.geom and normal_lines.frag), instanced or not.
inline ProgramVariant plainVariant(ProgramKind kind, bool instanced) {
    ProgramVariant v;
    v.kind = kind;
    v.num_lights = 0;
    v.instanced = instanced;
    return v;
}
inline ProgramVariant normalLinesVariant(bool instanced) { return plainVariant(ProgramKind::NormalLines, instanced); }
inline ProgramVariant idVariant(bool instanced) { return plainVariant(ProgramKind::Id, instanced); }

inline ProgramVariant gizmoVariant() {
    ProgramVariant v;
    v.kind = ProgramKind::Gizmo;
    return v;
}
// Light markers and the selection outline: C = C_o, no fog, no debug view, the scene's lights.
inline ProgramVariant unlitVariant(const Scene& scene) {
    SceneObject plain;
    Scene bare;
    bare.lights = scene.lights;
    ProgramVariant v = variantFor(bare, plain, "");
    v.kind = ProgramKind::Unlit;
    return v;
}

inline ProgramVariant skyboxVariant() {
    ProgramVariant v;
    v.kind = ProgramKind::Skybox;
    return v;
}

}  // namespace sp
