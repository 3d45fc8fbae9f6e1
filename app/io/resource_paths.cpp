#include "io/resource_paths.h"

#include <filesystem>
#include <fstream>
#include <cstdlib>
#include <stdexcept>
#include <vector>
#include <unistd.h>

namespace sp {

namespace fs = std::filesystem;

namespace {
fs::path executableDir() {
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : exe.parent_path();
}
}  // namespace

ResourceDirs findResourceDirs(const std::string& shader_dir_override) {
    std::vector<fs::path> candidates;
    if (const char* env = std::getenv("SHADER_PLAYGROUND_ROOT")) candidates.emplace_back(env);
    fs::path exe_dir = executableDir();
    if (!exe_dir.empty()) candidates.push_back(exe_dir.parent_path() / "share" / "shader-playground");
    // A build tree: CMake writes the source tree's path into shader-playground-source beside the program
    // (or a folder up, for the benchmarks). Nothing of the build tree is compiled into the program, so an
    // installed copy never looks there.
    for (const fs::path& dir : {exe_dir, exe_dir.parent_path()}) {
        if (dir.empty()) continue;
        std::ifstream marker(dir / "shader-playground-source");
        std::string line;
        if (marker && std::getline(marker, line) && !line.empty() && line.size() < 4096) candidates.emplace_back(line);
    }
    std::error_code ec;
    for (const fs::path& c : candidates) {
        if (fs::is_directory(c / "shaders", ec)) {
            ResourceDirs d;
            d.root = fs::absolute(c).lexically_normal().string();
            d.shaders = (shader_dir_override.empty() ? fs::absolute(c / "shaders") : fs::absolute(shader_dir_override))
                            .lexically_normal()
                            .string();
            d.presets = fs::absolute(c / "presets").lexically_normal().string();
            d.assets = fs::absolute(c / "assets").lexically_normal().string();
            return d;
        }
    }
    if (!shader_dir_override.empty()) {
        fs::path root = fs::path(shader_dir_override).parent_path();
        return {root.string(), shader_dir_override, (root / "presets").string(), (root / "assets").string()};
    }
    throw std::runtime_error("cannot find the shaders/ folder in " + (exe_dir.parent_path() / "share" / "shader-playground").string() +
                             " (nor a build tree's, nor $SHADER_PLAYGROUND_ROOT); reinstall, or pass --shader-dir");
}

std::string presetFolder(const std::string& preset_path) {
    std::error_code ec;
    fs::path abs = fs::absolute(fs::path(preset_path), ec);
    if (ec) abs = fs::path(preset_path);
    return abs.lexically_normal().parent_path().string();
}

std::string resolveAssetPath(const std::string& path, const std::string& preset_dir, const std::string& assets_dir) {
    std::error_code ec;
    std::filesystem::path p(path);
    if (p.is_absolute()) return std::filesystem::exists(p, ec) ? p.string() : std::string();
    for (const std::string& dir : {preset_dir, assets_dir}) {
        if (dir.empty()) continue;
        std::filesystem::path candidate = std::filesystem::path(dir) / p;
        if (std::filesystem::exists(candidate, ec)) return candidate.lexically_normal().string();
    }
    return {};
}

}  // namespace sp
