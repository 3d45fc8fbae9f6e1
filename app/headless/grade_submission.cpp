#include "headless/grade_submission.h"

#include <algorithm>
#include <set>

#include "headless/grade_rubric.h"
#include "scene/preset.h"

namespace sp {

namespace fs = std::filesystem;

namespace {

constexpr size_t kMaxStudents = 10000;

bool ignoredName(const std::string& name) { return name.empty() || name[0] == '.' || name == "__MACOSX"; }

// The shader files of the playground (shaders/*.vert, .frag, .geom, .glsl) by file name.
std::set<std::string> builtinShaderNames(const std::string& shader_dir) {
    std::set<std::string> names;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(shader_dir, ec))
        if (e.is_regular_file(ec)) names.insert(e.path().filename().string());
    return names;
}

bool isRegular(const fs::path& p) {
    std::error_code ec;
    return fs::symlink_status(p, ec).type() == fs::file_type::regular;
}

// Where a preset's shader path may be in the submission: the path itself when it is relative and stays
// inside, then its file name.
std::vector<fs::path> candidates(const std::string& rel) {
    std::vector<fs::path> out;
    const fs::path p = fs::path(rel).lexically_normal();
    const bool inside = p.is_relative() && !p.empty() && *p.begin() != "..";
    if (inside) out.push_back(p);
    if (!p.filename().empty() && (!inside || p.filename() != p)) out.push_back(p.filename());
    return out;
}

}  // namespace

std::vector<fs::path> listSubmissions(const std::string& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw GradeError("--grade " + dir + ": not a directory");
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        // A link to a folder is not a submission: it could be any folder of the machine.
        if (e.symlink_status(ec).type() != fs::file_type::directory || ignoredName(e.path().filename().string())) continue;
        out.push_back(e.path());
        if (out.size() > kMaxStudents) throw GradeError("--grade " + dir + ": more than 10,000 submissions");
    }
    if (out.empty()) out.push_back(fs::path(dir));
    std::sort(out.begin(), out.end());
    return out;
}

SandboxedSubmission sandboxSubmission(const fs::path& submission, const fs::path& sandbox) {
    SandboxedSubmission s;
    s.copy = copyRegularTree(submission.string(), sandbox.string());
    s.root = sandbox;
    s.sandbox = sandbox;
    // A zip of one folder (and __MACOSX, left out): the files are in that folder.
    for (int depth = 0; depth < 8; ++depth) {
        std::error_code ec;
        std::vector<fs::path> folders;
        bool files = false;
        for (const auto& e : fs::directory_iterator(s.root, ec)) {
            if (e.symlink_status(ec).type() == fs::file_type::directory) folders.push_back(e.path());
            else files = true;
        }
        if (files || folders.size() != 1) break;
        s.root = folders.front();
    }
    return s;
}

Substitution substitute(const Scene& scene, const SandboxedSubmission& submission, const std::string& shader_dir,
                        const fs::path& work) {
    Substitution s;
    const fs::path& root = submission.root;
    // Why a file the test wants was left out of the copy (a link, a FIFO, too big): said rather than "none of".
    auto whySkipped = [&](const fs::path& in_root) {
        return submission.copy.whySkipped((root / in_root).lexically_relative(submission.sandbox).string());
    };
    for (const auto& [key, rel] : {std::pair<std::string, std::string>{"shading.vertex", scene.shading.vertex},
                                   {"shading.fragment", scene.shading.fragment}}) {
        if (rel.empty()) continue;
        s.wanted.push_back(rel);
        bool found = false;
        std::string why;
        for (const fs::path& c : candidates(rel)) {
            if (isRegular(root / c)) {
                s.sets.push_back(key + "=" + tomlStringValue((root / c).lexically_normal().string()));
                s.used.push_back(c.string());
                found = true;
                break;
            }
            if (why.empty()) why = whySkipped(c);
        }
        if (!found) {
            s.kept.push_back(rel);
            if (!why.empty()) s.why_missing.push_back(fs::path(rel).filename().string() + ": " + why);
        }
    }
    const std::set<std::string> builtins = builtinShaderNames(shader_dir);
    std::vector<fs::path> replaced;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(root, ec))
        if (isRegular(e.path()) && builtins.count(e.path().filename().string())) replaced.push_back(e.path());
    for (const std::string& name : builtins) {
        const std::string why = whySkipped(name);
        if (!why.empty()) s.why_missing.push_back(name + ": " + why);
    }
    if (replaced.empty()) return s;
    // The playground's shaders, the submission's files over them. Copies, not links: an #include is
    // resolved to the real file and must stay inside the shader folder.
    const fs::path overlay = work / "shaders";
    fs::create_directories(overlay, ec);
    for (const std::string& name : builtins)
        fs::copy_file(fs::path(shader_dir) / name, overlay / name, fs::copy_options::overwrite_existing, ec);
    for (const fs::path& p : replaced) {
        fs::copy_file(p, overlay / p.filename(), fs::copy_options::overwrite_existing, ec);
        s.used.push_back(p.filename().string());
    }
    s.shader_dir = overlay.string();
    return s;
}

}  // namespace sp
