#include "headless/run_inputs.h"

#include <filesystem>

#include "headless/preset_render.h"

namespace sp {

namespace fs = std::filesystem;

void RunInputs::addFile(const std::string& path, const std::string& what) {
    if (path.empty() || path == "-") return;
    inputs_.push_back({identify(path), path, what, false});
}

void RunInputs::addFolder(const std::string& path, const std::string& what) {
    if (path.empty()) return;
    inputs_.push_back({identify(path), path, what, true});
}

void RunInputs::addSceneFiles(const Scene& scene, const std::string& preset_dir, const std::string& assets_dir) {
    auto add = [&](const std::string& name, const std::string& key) {
        if (name.empty()) return;
        for (const fs::path& base : {fs::path(preset_dir), fs::path(assets_dir)}) {
            const fs::path p = fs::path(name).is_absolute() ? fs::path(name) : base / name;
            std::error_code ec;
            if (fs::exists(p, ec)) inputs_.push_back({identify(p.string()), p.string(), "read by " + key, fs::is_directory(p, ec)});
        }
    };
    if (scene.skybox.source != "gradient") add(scene.skybox.source, "skybox.source");
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& o = scene.objects[i];
        const std::string prefix = objectKeyPrefix(scene, i);
        const ShadingSettings shading = effectiveShading(scene, o);
        add(shading.vertex, prefix + "shading.vertex");
        add(shading.fragment, prefix + "shading.fragment");
        if (!isBuiltinMesh(o.mesh.source)) add(o.mesh.source, prefix + "mesh.source");
        for (const auto& [slot, source] : {std::pair<const char*, const std::string*>{"diffuse", &o.texture.diffuse},
                                           {"normal", &o.texture.normal},
                                           {"height", &o.texture.height},
                                           {"specular", &o.texture.specular}})
            if (!isBuiltinTexture(*source)) add(*source, prefix + "texture." + slot);
    }
}

PlannedOutput plannedOutput(const std::string& option, const std::string& path, const std::string& except) {
    PlannedOutput o{option, path, identify(path), std::nullopt};
    if (!except.empty()) o.except = identify(except);
    return o;
}

std::optional<std::string> RunInputs::clash(const PlannedOutput& out, const Input& in) {
    if (out.except && sameFile(in.id, *out.except)) return std::nullopt;
    const bool hit = in.folder ? within(out.id, in.id) : sameFile(out.id, in.id);
    if (!hit) return std::nullopt;
    const std::string where = in.folder && !sameFile(out.id, in.id) ? "is inside " + in.path + ", " : "is " + in.path + ", ";
    return out.option + " " + out.path + ": " + where + in.what +
           " of this run; an output never overwrites an input (write it elsewhere" +
           (in.what.find("reference") != std::string::npos ? ", or pass --update-references to replace the references" : "") +
           ")";
}

void RunInputs::check(const std::vector<PlannedOutput>& outputs) const {
    for (const PlannedOutput& out : outputs)
        for (const Input& in : inputs_)
            if (auto message = clash(out, in)) throw BadInput(*message);
}

void RunInputs::checkRead(const std::string& path, const std::string& what, const std::vector<PlannedOutput>& outputs) {
    const Input in{identify(path), path, what, false};
    for (const PlannedOutput& out : outputs)
        if (auto message = clash(out, in)) throw BadInput(*message);
}

}  // namespace sp
