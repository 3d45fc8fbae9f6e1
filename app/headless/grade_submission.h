// A student's submission as the grader takes it: found in the class folder, copied into a private
// sandbox (core/tree_copy: regular files only, no link followed, sizes capped, hidden files and
// __MACOSX left out), unwrapped when a zip put it inside one folder, and matched with the shader files
// a rubric test's preset uses.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/tree_copy.h"
#include "scene/scene.h"

namespace sp {

// The submissions of `dir`: each of its folders (not a link, not hidden, not __MACOSX), sorted by name;
// a folder without one is a single submission itself. Throws GradeError.
std::vector<std::filesystem::path> listSubmissions(const std::string& dir);

// A submission copied into the sandbox.
struct SandboxedSubmission {
    std::filesystem::path sandbox;  // the copy
    std::filesystem::path root;     // where its files are: the copy, or the one folder a zip wrapped them in
    CopiedTree copy;
};
// Copies `submission` to `sandbox` (a new folder). Throws std::runtime_error when writing fails.
SandboxedSubmission sandboxSubmission(const std::filesystem::path& submission, const std::filesystem::path& sandbox);

// What a submission puts in place of a test preset's shaders: --set for the custom ones, and a shader
// folder with the submission's replacements of the playground's own shaders over copies of them.
struct Substitution {
    std::vector<std::string> sets;
    std::string shader_dir;           // "" when the submission replaces no built-in shader
    std::vector<std::string> used;    // the submission's files used, relative to its root
    std::vector<std::string> wanted;  // the files looked for, for the message when none is there
    std::vector<std::string> kept;    // of those, the ones it lacks: the reference's are drawn
    // Files it holds that were left out of the copy, by the name a test wants ("wave.frag: a symbolic
    // link (links are not followed)"): the test is not graded.
    std::vector<std::string> why_missing;
};
// `work`: a fresh folder for the shader overlay. A preset path that is absolute or leads out of its
// folder is looked up by its file name alone: never outside the submission.
Substitution substitute(const Scene& scene, const SandboxedSubmission& submission, const std::string& shader_dir,
                        const std::filesystem::path& work);

}  // namespace sp
