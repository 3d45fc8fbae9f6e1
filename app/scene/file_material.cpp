#include "scene/file_material.h"

#include "scene/schema.h"

namespace sp {

Surface presetSurface(const SceneObject& object) {
    return Surface{object.material, object.texture, object.normal_map};
}

Surface fileSurface(const SceneObject& object, const FileMaterial& m) {
    Surface s = presetSurface(object);
    // The file's value unless the preset sets the key.
    auto take = [&](const char* key, auto& to, const auto& from) {
        if (!object.presetSets(key)) to = from;
    };
    if (m.color) take("material.color", s.material.color, *m.color);
    if (m.ambient) take("material.ambient", s.material.ambient, *m.ambient);
    if (m.specular) take("material.specular", s.material.specular, *m.specular);
    if (m.shininess) take("material.shininess", s.material.shininess, *m.shininess);
    if (!m.diffuse_map.empty()) take("texture.diffuse", s.texture.diffuse, m.diffuse_map);
    if (!m.specular_map.empty()) take("texture.specular", s.texture.specular, m.specular_map);
    if (!m.normal_map.empty()) {
        take("texture.normal", s.texture.normal, m.normal_map);
        take("normal_map.enabled", s.normal_map.enabled, true);
        if (m.normal_strength) take("normal_map.strength", s.normal_map.strength, *m.normal_strength);
    }
    return s;
}

void markEditedPresetKeys(const SceneObject& before, SceneObject& after) {
    for (const schema::ObjectTable& t : schema::presetSchema().object_tables) {
        if (!t.from_file_materials) continue;
        for (const schema::KeySpec& k : t.spec->keys)
            if (k.valueText(t.in_const(before)) != k.valueText(t.in_const(after)))
                after.markPresetKey(t.spec->name + "." + k.name);
    }
}

}  // namespace sp
