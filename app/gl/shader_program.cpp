#include "gl/shader_program.h"

#include <algorithm>
#include <cstring>
#include <optional>
#include <sstream>

#include "core/text_scan.h"

namespace sp::gl {

std::string Diagnostic::format() const {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line);
    return s + ": " + message;
}

namespace {

std::string shaderLog(GLuint shader) {
    GLint len = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
    std::string log(size_t(std::max(len, 1)), '\0');
    glGetShaderInfoLog(shader, len, nullptr, log.data());
    log.resize(std::strlen(log.c_str()));
    return log;
}

std::string programLog(GLuint program) {
    GLint len = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &len);
    std::string log(size_t(std::max(len, 1)), '\0');
    glGetProgramInfoLog(program, len, nullptr, log.data());
    log.resize(std::strlen(log.c_str()));
    return log;
}

}  // namespace

namespace {

// A log line's place and message: Mesa "0:LINE(COL): message" or NVIDIA
// "0(LINE) : message". Scanned left to right, no regex.
struct LogLine {
    int line = 0;
    std::string_view message;
};

std::optional<LogLine> scanLogLine(std::string_view text) {
    LineScanner s(text);
    s.skipSpace();
    if (!s.number()) return std::nullopt;
    LogLine out;
    if (s.eat(':')) {  // Mesa
        auto line = s.number();
        if (!line || !s.eat('(') || !s.number() || !s.eat(')') || !s.eat(':')) return std::nullopt;
        out.line = *line;
    } else if (s.eat('(')) {  // NVIDIA
        auto line = s.number();
        if (!line || !s.eat(')')) return std::nullopt;
        s.skipSpace();
        if (!s.eat(':')) return std::nullopt;
        out.line = *line;
    } else {
        return std::nullopt;
    }
    s.skipSpace();
    out.message = s.rest();
    return out;
}

}  // namespace

std::vector<Diagnostic> parseInfoLog(const std::string& log, const ShaderSource* source,
                                     const std::string& fallback_file) {
    std::vector<Diagnostic> out;
    std::string_view rest(log);
    while (!rest.empty()) {
        const size_t nl = rest.find('\n');
        std::string_view text = rest.substr(0, nl);
        rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
        if (text.empty()) continue;
        Diagnostic d;
        d.file = fallback_file;
        if (auto parsed = scanLogLine(text)) {
            if (source) {
                SourceLocation loc = source->locate(parsed->line);
                d.file = loc.file.empty() ? fallback_file : loc.file;
                d.line = loc.line;
                // The line as the compiler saw it: never re-read from disk (a file may have changed,
                // and only shader text that was compiled is ever quoted).
                if (loc.line > 0) d.source_line = source->lineText(parsed->line);
            } else {
                d.line = parsed->line;
            }
            d.message = std::string(parsed->message);
        } else {
            d.message = std::string(text);
        }
        out.push_back(std::move(d));
    }
    return out;
}

BuildResult buildProgram(const std::vector<StageSource>& stages, const std::string& name) {
    BuildResult result;
    std::vector<Shader> shaders;
    bool ok = true;
    for (const StageSource& s : stages) {
        Shader shader(glCreateShader(s.stage));
        const std::string main_file = s.source.files.empty() ? name : s.source.files.front();
        label(GL_SHADER, shader.id(), main_file);
        const char* text = s.source.text.c_str();
        glShaderSource(shader.id(), 1, &text, nullptr);
        glCompileShader(shader.id());
        GLint status = 0;
        glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &status);
        auto diags = parseInfoLog(shaderLog(shader.id()), &s.source, main_file);
        result.diagnostics.insert(result.diagnostics.end(), diags.begin(), diags.end());
        if (!status) {
            ok = false;
            if (diags.empty()) result.diagnostics.push_back({main_file, 0, "failed to compile", {}});
        }
        shaders.push_back(std::move(shader));
    }
    if (!ok) return result;
    Program program(glCreateProgram());
    label(GL_PROGRAM, program.id(), name);
    for (const Shader& s : shaders) glAttachShader(program.id(), s.id());
    glLinkProgram(program.id());
    GLint status = 0;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &status);
    for (const Shader& s : shaders) glDetachShader(program.id(), s.id());
    if (!status) {
        auto diags = parseInfoLog(programLog(program.id()), nullptr, name);
        if (diags.empty()) diags.push_back({name, 0, "failed to link", {}});
        result.diagnostics.insert(result.diagnostics.end(), diags.begin(), diags.end());
        return result;
    }
    result.program = std::move(program);
    return result;
}

}  // namespace sp::gl
