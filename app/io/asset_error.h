// A missing, unreadable or corrupt asset (model, image), named by its file.
#pragma once

#include <stdexcept>
#include <string>

namespace sp {

struct AssetError : std::runtime_error {
    std::string file;
    explicit AssetError(const std::string& file_, const std::string& message)
        : std::runtime_error(file_ + ": " + message), file(file_) {}
    // A name that resolved to nothing: "sphese is neither a built-in ... nor a file ...".
    struct Unresolved {};
    AssetError(Unresolved, const std::string& name, const std::string& rest)
        : std::runtime_error(name + " " + rest), file(name) {}
};

// An asset that failed, tied to the preset key that names it, so the front
// end can say where: `presets/x.toml:4:10: mesh.source: sphese is neither ...`
// (scene/preset.h, describeKeyProblem).
struct AssetProblem {
    std::string key;      // "mesh.source", "texture.diffuse", "skybox.source"
    std::string message;  // what is wrong, naming the file when there is one
    std::string text() const { return key + ": " + message; }
};

}  // namespace sp
