#include "io/glsl_include.h"

#include <algorithm>
#include <filesystem>
#include <regex>
#include <sstream>

#include "core/atomic_file.h"

namespace sp {

namespace {

namespace fs = std::filesystem;

struct Expander {
    ShaderSource out;
    std::vector<std::string> stack;  // files being expanded, for cycle detection
    std::vector<std::string> defines;  // emitted after #version
    std::vector<std::string> library_dirs;
    std::vector<std::string>* touched = nullptr;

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

    void emit(const std::string& line, const std::string& file, int number) {
        out.text += line + "\n";
        out.line_map.push_back({file, number});
    }

    void expand(const std::string& file, const std::string& from_file, int from_line) {
        if (touched && std::find(touched->begin(), touched->end(), file) == touched->end()) touched->push_back(file);
        std::string text;
        try {
            text = readFile(file);
        } catch (const std::exception&) {
            std::error_code ec;
            const bool gone = !fs::exists(file, ec);
            if (from_file.empty())
                throw IncludeError(file, 0, gone ? "shader file is gone (deleted or renamed)" : "cannot read shader file");
            throw IncludeError(from_file, from_line,
                               "included file \"" + file + "\" " + (gone ? "does not exist" : "cannot be read"));
        }
        if (std::find(stack.begin(), stack.end(), file) != stack.end()) {
            std::string chain;
            for (auto& f : stack) chain += f + " -> ";
            throw IncludeError(from_file, from_line, "include cycle: " + chain + file);
        }
        stack.push_back(file);
        if (std::find(out.files.begin(), out.files.end(), file) == out.files.end()) out.files.push_back(file);
        static const std::regex include_re(R"(^\s*#\s*include\s*"([^"]+)\"\s*(//.*)?$)");
        static const std::regex bad_include_re(R"(^\s*#\s*include\b.*$)");
        static const std::regex version_re(R"(^\s*#\s*version\b.*$)");
        std::istringstream in(text);
        std::string line;
        int number = 0;
        const bool top = from_file.empty();
        while (std::getline(in, line)) {
            ++number;
            if (!line.empty() && line.back() == '\r') line.pop_back();
            std::smatch m;
            if (std::regex_match(line, m, include_re)) {
                expand(resolve(file, m[1].str()), file, number);
            } else if (std::regex_match(line, bad_include_re)) {
                throw IncludeError(file, number, "malformed #include: expected #include \"file.glsl\"");
            } else if (top && std::regex_match(line, version_re)) {
                emit(line, file, number);
                for (const std::string& d : defines) emit(d, "", 0);
            } else if (!top && std::regex_match(line, version_re)) {
                throw IncludeError(file, number, "an included file must not have a #version line");
            } else {
                emit(line, file, number);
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

ShaderSource expandShaderFile(const std::string& path, const std::vector<std::string>& defines,
                              const std::vector<std::string>& library_dirs, std::vector<std::string>* touched) {
    Expander e;
    e.defines = defines;
    e.library_dirs = library_dirs;
    e.touched = touched;
    e.expand(fs::path(path).lexically_normal().string(), "", 0);
    if (e.out.text.find("#version") == std::string::npos)
        throw IncludeError(path, 1, "a shader must start with a #version line");
    return std::move(e.out);
}

}  // namespace sp
