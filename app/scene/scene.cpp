#include "scene/scene.h"

namespace sp {

bool isBuiltinMesh(const std::string& source) {
    static const char* const kBuiltins[] = {"sphere", "cube",  "plane",   "quad",
                                            "triangle", "torus", "cylinder"};
    for (const char* b : kBuiltins)
        if (source == b) return true;
    return false;
}

bool effectiveFit(const MeshSettings& mesh) {
    return mesh.fit_given ? mesh.fit : !isBuiltinMesh(mesh.source);
}

const char* toString(Projection p) {
    return p == Projection::Perspective ? "perspective" : "orthographic";
}

const char* toString(ShadingModel m) {
    switch (m) {
        case ShadingModel::Flat: return "flat";
        case ShadingModel::Gouraud: return "gouraud";
        case ShadingModel::Phong: return "phong";
        case ShadingModel::Custom: return "custom";
    }
    return "phong";
}

const char* toString(DebugView v) {
    switch (v) {
        case DebugView::Shaded: return "shaded";
        case DebugView::Normals: return "normals";
        case DebugView::Depth: return "depth";
        case DebugView::Uv: return "uv";
    }
    return "shaded";
}

}  // namespace sp
