#include "scene/scene.h"

#include "scene/schema.h"

#include <algorithm>

namespace sp {

bool savesAsTopLevelObject(const Scene& scene) {
    if (scene.objects.size() != 1) return false;
    const SceneObject& o = scene.objects.front();
    return o.name.empty() && o.visible && o.instances == InstanceSettings{} && o.shading.keys.empty() &&
           o.depth.keys.empty();
}

std::string objectKeyPrefix(const Scene& scene, size_t index) {
    return savesAsTopLevelObject(scene) ? std::string() : "objects." + std::to_string(index) + ".";
}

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

bool isBuiltinTexture(const std::string& source) {
    return source == "checker" || source == "uv_grid" || source == "bricks" || source == "noise";
}

bool usesMipmaps(TextureFilter f) {
    return f != TextureFilter::Nearest && f != TextureFilter::Linear;
}

namespace {
// The scene's value with the keys the object overrides, by the schema's declarations.
template <class Settings>
Settings withOverride(const Settings& scene_value, const ObjectOverride<Settings>& o, const schema::SectionSpec& spec) {
    Settings out = scene_value;
    for (const std::string& key : o.keys)
        if (const schema::KeySpec* k = spec.find(key)) k->copy(&o.values, &out);
    return out;
}
}  // namespace

ShadingSettings effectiveShading(const Scene& scene, const SceneObject& object) {
    return object.shading.keys.empty() ? scene.shading
                                       : withOverride(scene.shading, object.shading, schema::presetSchema().shading);
}

DepthSettings effectiveDepth(const Scene& scene, const SceneObject& object) {
    return object.depth.keys.empty() ? scene.depth : withOverride(scene.depth, object.depth, schema::presetSchema().depth);
}

bool SceneObject::presetSets(const std::string& key) const {
    return std::binary_search(preset_keys.begin(), preset_keys.end(), key);
}

void SceneObject::markPresetKey(const std::string& key) {
    auto it = std::lower_bound(preset_keys.begin(), preset_keys.end(), key);
    if (it == preset_keys.end() || *it != key) preset_keys.insert(it, key);
}

std::string objectLabel(const SceneObject& object, size_t index) {
    return object.name.empty() ? "objects." + std::to_string(index) : object.name;
}

// Names used in presets, the UI and messages: the schema's.
const char* toString(Projection p) { return schema::presetSchema().projections.nameOf(int(p)); }
const char* toString(ShadingModel m) { return schema::presetSchema().shading_models.nameOf(int(m)); }
const char* toString(DebugView v) { return schema::presetSchema().debug_views.nameOf(int(v)); }
const char* toString(TextureFilter f) { return schema::presetSchema().min_filters.nameOf(int(f)); }
const char* toString(WrapMode w) { return schema::presetSchema().wrap_modes.nameOf(int(w)); }
const char* toString(ParallaxMode m) { return schema::presetSchema().parallax_modes.nameOf(int(m)); }
const char* toString(DepthFunc f) { return schema::presetSchema().depth_funcs.nameOf(int(f)); }
const char* toString(MeshNormals n) { return schema::presetSchema().mesh_normals.nameOf(int(n)); }
const char* toString(MeshMaterials m) { return schema::presetSchema().mesh_materials.nameOf(int(m)); }
const char* toString(CameraTrack c) { return schema::presetSchema().camera_tracks.nameOf(int(c)); }

}  // namespace sp
