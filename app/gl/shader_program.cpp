#include "gl/shader_program.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>

namespace sp::gl {

std::string Diagnostic::format() const {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line);
    return s + ": " + message;
}

namespace {

std::string lineOf(const std::string& file, int line) {
    if (line <= 0) return {};
    std::ifstream in(file);
    std::string text;
    for (int i = 0; i < line && std::getline(in, text); ++i) {
    }
    return in ? text : std::string();
}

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

std::vector<Diagnostic> parseInfoLog(const std::string& log, const ShaderSource* source,
                                     const std::string& fallback_file) {
    static const std::regex mesa(R"(^\s*(\d+):(\d+)\((\d+)\):\s*(.*)$)");
    static const std::regex nvidia(R"(^\s*(\d+)\((\d+)\)\s*:\s*(.*)$)");
    std::vector<Diagnostic> out;
    std::istringstream in(log);
    std::string text;
    while (std::getline(in, text)) {
        if (text.empty()) continue;
        std::smatch m;
        Diagnostic d;
        d.file = fallback_file;
        if (std::regex_match(text, m, mesa) || std::regex_match(text, m, nvidia)) {
            int line = std::stoi(m[2].str());
            if (source) {
                SourceLocation loc = source->locate(line);
                d.file = loc.file.empty() ? fallback_file : loc.file;
                d.line = loc.line;
            } else {
                d.line = line;
            }
            d.message = m[m.size() - 1].str();
        } else {
            d.message = text;
        }
        d.source_line = lineOf(d.file, d.line);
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
