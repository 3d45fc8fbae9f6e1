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
        case DebugView::MipLevels: return "mip_levels";
        case DebugView::Tangents: return "tangents";
    }
    return "shaded";
}

bool isBuiltinTexture(const std::string& source) {
    return source == "checker" || source == "uv_grid" || source == "bricks" || source == "noise";
}

bool usesMipmaps(TextureFilter f) {
    return f != TextureFilter::Nearest && f != TextureFilter::Linear;
}

const char* toString(TextureFilter f) {
    switch (f) {
        case TextureFilter::Nearest: return "nearest";
        case TextureFilter::Linear: return "linear";
        case TextureFilter::NearestMipmapNearest: return "nearest_mipmap_nearest";
        case TextureFilter::LinearMipmapNearest: return "linear_mipmap_nearest";
        case TextureFilter::NearestMipmapLinear: return "nearest_mipmap_linear";
        case TextureFilter::LinearMipmapLinear: return "linear_mipmap_linear";
    }
    return "linear";
}

const char* toString(WrapMode w) {
    switch (w) {
        case WrapMode::Repeat: return "repeat";
        case WrapMode::MirroredRepeat: return "mirrored_repeat";
        case WrapMode::ClampToEdge: return "clamp_to_edge";
        case WrapMode::ClampToBorder: return "clamp_to_border";
    }
    return "repeat";
}

const char* toString(ParallaxMode m) {
    switch (m) {
        case ParallaxMode::Off: return "off";
        case ParallaxMode::Offset: return "offset";
        case ParallaxMode::Steep: return "steep";
        case ParallaxMode::Occlusion: return "occlusion";
    }
    return "off";
}

}  // namespace sp
