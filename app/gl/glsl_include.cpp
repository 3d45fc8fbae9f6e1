#include "gl/glsl_include.h"

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <filesystem>

#include "core/bounded_read.h"
#include "core/text_scan.h"

namespace sp {

namespace {

namespace fs = std::filesystem;

// What one line of GLSL is to the expander.
struct Directive {
    enum Kind { Other, Include, BadInclude, Version } kind = Other;
    std::string name;  // the file of an #include
};

// `#include "name"` (an optional // comment after it), `#version ...`, a
// malformed `#include`, or anything else. Linear in the line's length.
Directive classify(std::string_view line) {
    LineScanner s(line);
    s.skipSpace();
    if (!s.eat('#')) return {};
    s.skipSpace();
    if (s.eatWord("version")) return {Directive::Version, {}};
    if (!s.eatWord("include")) return {};
    s.skipSpace();
    if (!s.eat('"')) return {Directive::BadInclude, {}};
    auto name = s.until('"');
    if (!name || name->empty()) return {Directive::BadInclude, {}};
    s.skipSpace();
    if (!s.atEnd() && !(s.eat('/') && s.eat('/'))) return {Directive::BadInclude, {}};
    return {Directive::Include, std::string(*name)};
}

// The folder `path` is in after symlinks ("" if it cannot be resolved).
std::string realFolder(const std::string& dir) {
    char buf[PATH_MAX];
    return ::realpath(dir.empty() ? "." : dir.c_str(), buf) ? std::string(buf) : std::string();
}

bool inside(const std::string& path, const std::string& root) {
    if (root.empty()) return false;
    if (root == "/") return true;
    return path.size() > root.size() && path.compare(0, root.size(), root) == 0 && path[root.size()] == '/';
}

constexpr size_t kMaxIncludeName = 1024;

struct Expander {
    ShaderSource out;
    std::vector<std::string> stack;  // files being expanded, for cycle detection
    std::vector<std::string> defines;  // emitted after #version
    std::vector<std::string> library_dirs;
    std::vector<std::string> allowed_roots;  // real paths of the folders includes may come from
    std::vector<std::string>* touched = nullptr;
    size_t budget = kMaxTextFileBytes;  // bytes left for the main file and all it includes

    // Beside the including file first, then the library folders.
    std::string resolve(const std::string& including, const std::string& name) const {
        fs::path beside = (fs::path(including).parent_path() / name).lexically_normal();
        std::error_code ec;
        if (fs::exists(beside, ec) || fs::path(name).is_absolute()) return beside.string();
        for (const std::string& d : library_dirs) {
            fs::path p = (fs::path(d) / name).lexically_normal();
            if (fs::exists(p, ec)) return p.string();
        }
        return beside.string();
    }

    // Whether `file` (after symlinks; lexically when it does not exist) lies in an allowed folder.
    bool allowed(const std::string& file) const {
        char buf[PATH_MAX];
        std::string real;
        if (::realpath(file.c_str(), buf)) {
            real = buf;
        } else {
            std::error_code ec;
            real = fs::weakly_canonical(fs::absolute(file, ec), ec).string();
        }
        return std::any_of(allowed_roots.begin(), allowed_roots.end(),
                           [&](const std::string& r) { return inside(real, r); });
    }

    void emit(std::string_view line, const std::string& file, int number) {
        out.text.append(line);
        out.text += '\n';
        out.line_map.push_back({file, number});
    }

    void expand(const std::string& file, const std::string& from_file, int from_line) {
        const bool top = from_file.empty();
        if (!top && !allowed(file))
            throw IncludeError(from_file, from_line,
                               "include outside the allowed folders (the including file's folder, the preset's "
                               "folder and the shader folder)");
        if (int(stack.size()) > kMaxIncludeDepth)
            throw IncludeError(from_file, from_line,
                               "includes nest more than " + std::to_string(kMaxIncludeDepth) + " deep");
        if (touched && std::find(touched->begin(), touched->end(), file) == touched->end()) touched->push_back(file);
        if (std::find(stack.begin(), stack.end(), file) != stack.end()) {
            std::string chain;
            for (auto& f : stack) chain += f + " -> ";
            throw IncludeError(from_file, from_line, "include cycle: " + chain + file);
        }
        std::string text;
        try {
            text = readRegularFile(file, budget);
        } catch (const FileRefused& e) {
            const bool gone = e.reason == "no such file";
            std::string reason = e.reason;
            if (reason.rfind("is ", 0) == 0 && reason.find("the limit") != std::string::npos)
                reason = "is too big: a shader and all it includes may hold at most " + formatBytes(kMaxTextFileBytes);
            if (top) throw IncludeError(file, 0, gone ? "shader file is gone (deleted or renamed)" : "shader file " + reason);
            throw IncludeError(from_file, from_line,
                               "included file \"" + file + "\" " + (gone ? "does not exist" : reason));
        }
        budget -= text.size();
        stack.push_back(file);
        if (std::find(out.files.begin(), out.files.end(), file) == out.files.end()) out.files.push_back(file);
        std::string_view rest(text);
        int number = 0;
        while (!rest.empty()) {
            const size_t nl = rest.find('\n');
            std::string_view line = rest.substr(0, nl);
            rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
            ++number;
            if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
            const Directive d = classify(line);
            switch (d.kind) {
                case Directive::Include:
                    // Longer than any path the OS resolves: say so rather than "outside" or "missing".
                    if (d.name.size() > kMaxIncludeName)
                        throw IncludeError(file, number, "#include names a file of " + std::to_string(d.name.size()) +
                                                             " characters; at most " + std::to_string(kMaxIncludeName) +
                                                             " are allowed");
                    expand(resolve(file, d.name), file, number);
                    break;
                case Directive::BadInclude:
                    throw IncludeError(file, number, "malformed #include: expected #include \"file.glsl\"");
                case Directive::Version:
                    if (!top) throw IncludeError(file, number, "an included file must not have a #version line");
                    emit(line, file, number);
                    for (const std::string& def : defines) emit(def, "", 0);
                    break;
                case Directive::Other: emit(line, file, number); break;
            }
        }
        stack.pop_back();
    }
};

}  // namespace

SourceLocation ShaderSource::locate(int line) const {
    if (line >= 1 && size_t(line) <= line_map.size()) return line_map[size_t(line) - 1];
    return {files.empty() ? std::string() : files.front(), line};
}

std::string ShaderSource::lineText(int line) const {
    if (line < 1 || size_t(line) > line_map.size()) return {};
    size_t start = 0;
    for (int i = 1; i < line; ++i) {
        start = text.find('\n', start);
        if (start == std::string::npos) return {};
        ++start;
    }
    const size_t end = text.find('\n', start);
    return text.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

ShaderSource expandShaderFile(const std::string& path, const std::vector<std::string>& defines,
                              const std::vector<std::string>& library_dirs, std::vector<std::string>* touched) {
    Expander e;
    e.defines = defines;
    e.library_dirs = library_dirs;
    e.touched = touched;
    const std::string main = fs::path(path).lexically_normal().string();
    e.allowed_roots.push_back(realFolder(fs::path(main).parent_path().string()));
    for (const std::string& d : library_dirs) e.allowed_roots.push_back(realFolder(d));
    e.expand(main, "", 0);
    if (e.out.text.find("#version") == std::string::npos)
        throw IncludeError(path, 1, "a shader must start with a #version line");
    return std::move(e.out);
}

}  // namespace sp
