// The programs of the renderer's own passes (picking, normal lines, gizmos, the skybox): shared by
// the files the renderer's passes are in (renderer.cpp, renderer_overlays.cpp, renderer_picking.cpp).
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
inline ProgramVariant skyboxVariant() {
    ProgramVariant v;
    v.kind = ProgramKind::Skybox;
    return v;
}

}  // namespace sp
