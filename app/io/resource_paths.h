// Where shaders/, presets/ and assets/ are: $SHADER_PLAYGROUND_ROOT, beside the
// installed program (PREFIX/share/shader-playground), or in the source tree a
// build tree's program was built from (named by the file shader-playground-source
// that CMake writes beside it; no path is compiled into the program).
// Shaders are never copied into the build folder, so a user edits the files
// the program really reads.
#pragma once

#include <string>

namespace sp {

struct ResourceDirs {
    std::string root;     // the folder holding the three below
    std::string shaders;
    std::string presets;
    std::string assets;
};

// `shader_dir_override` (from --shader-dir) replaces only the shader folder.
// Throws std::runtime_error when no folder with shaders/ is found.
ResourceDirs findResourceDirs(const std::string& shader_dir_override = "");

// The absolute, normalized folder of a preset file ("x.toml" -> "/cwd"):
// what relative asset and shader paths in it are taken against.
std::string presetFolder(const std::string& preset_path);

// The file (or folder) an asset path in a preset names: as given when
// absolute, else relative to the preset's folder, then to assets/. "" when
// it exists in none of them.
std::string resolveAssetPath(const std::string& path, const std::string& preset_dir, const std::string& assets_dir);

}  // namespace sp
