// A model file's own material (OBJ's MTL, glTF 2.0's), as the loader read it,
// and how it combines with the preset: each [material], [texture] and
// [normal_map] key the preset sets wins (SceneObject::preset_keys); the others
// take the file's value where the file has one, else the preset's default.
//
// What a file gives (io/model_loader.cpp, docs/models.md):
//   OBJ/MTL: Kd -> material.color (white when map_Kd is given: the texture
//            alone is the colour, as Blender's importer draws it), Ka ->
//            material.ambient (mean of r, g, b), Ks -> material.specular (mean),
//            Ns -> material.shininess (at least 1), map_Kd -> texture.diffuse,
//            norm / map_Bump -> texture.normal with normal_map.enabled,
//            map_Ks -> texture.specular.
//   glTF 2.0: baseColorFactor -> material.color (multiplies the base-colour
//            texture, as the glTF spec says), baseColorTexture ->
//            texture.diffuse, normalTexture -> texture.normal with
//            normal_map.enabled (its scale -> normal_map.strength).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace sp {

struct FileMaterial {
    std::string name;                // as the file names it ("" when unnamed)
    std::optional<Vec3> color;
    std::optional<float> ambient, specular, shininess, normal_strength;
    // Texture files, resolved against the model's folder (a Windows path's '\' read as '/'), or "*N" for the
    // file's N-th embedded image; "" when the material has none.
    std::string diffuse_map, normal_map, specular_map;

    bool empty() const {
        return !color && !ambient && !specular && !shininess && !normal_strength && diffuse_map.empty() &&
               normal_map.empty() && specular_map.empty();
    }
    bool operator==(const FileMaterial&) const = default;
};

// What one part of an object is drawn with.
struct Surface {
    MaterialSettings material;
    TextureSettings texture;
    NormalMapSettings normal_map;
};

// The object's own [material], [texture] and [normal_map].
Surface presetSurface(const SceneObject& object);
// The file's material under the keys the preset sets.
Surface fileSurface(const SceneObject& object, const FileMaterial& material);

// After an edit (the UI's): the [material], [texture] and [normal_map] keys whose value differs between
// `before` and `after` become keys the preset sets on `after`, so that they win over the file's.
void markEditedPresetKeys(const SceneObject& before, SceneObject& after);

}  // namespace sp
