// The files a run reads, and the rule that no output of the run is one of them: --out, --out-dir's
// files, --diff, --video, --report and --save-preset are each checked, through `..`, `./`, symbolic and
// hard links (core/file_identity), against the presets, the references and the reference folder, the
// reports being merged, and every model, texture, shader and include a preset reads. A clash is bad
// input (exit 2), refused before anything is written; --update-references is the one run whose
// output is its reference, and --save-preset may write over its own preset (saving it is the point).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/file_identity.h"
#include "scene/scene.h"

namespace sp {

// A file the run will write, known before it starts.
struct PlannedOutput {
    std::string option, path;
    FileIdentity id;
    std::optional<FileIdentity> except;  // an input it may write over (the preset --save-preset saves)
};
PlannedOutput plannedOutput(const std::string& option, const std::string& path, const std::string& except = "");

class RunInputs {
public:
    // `what` says what the file is to the run, for the message: "the preset", "the reference (--compare)".
    void addFile(const std::string& path, const std::string& what);
    // Every file under `path` is an input (--compare-dir).
    void addFolder(const std::string& path, const std::string& what);
    // The files a scene names (custom shaders, the skybox, each object's mesh and textures), as found
    // beside the preset or in the assets folder, where they exist.
    void addSceneFiles(const Scene& scene, const std::string& preset_dir, const std::string& assets_dir);

    // Throws BadInput naming the first output that is an input, and the input.
    void check(const std::vector<PlannedOutput>& outputs) const;
    // A file a job read (known once it is prepared: includes, a model's own files), checked against
    // `outputs`: throws BadInput.
    static void checkRead(const std::string& path, const std::string& what, const std::vector<PlannedOutput>& outputs);

private:
    struct Input {
        FileIdentity id;
        std::string path, what;
        bool folder = false;
    };
    static std::optional<std::string> clash(const PlannedOutput& out, const Input& in);
    std::vector<Input> inputs_;
};

}  // namespace sp
