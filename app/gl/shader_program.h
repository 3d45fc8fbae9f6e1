// Compiling and linking GLSL into a program, or a list of diagnostics.
//
// A failed build returns diagnostics {file, line, message} and no program:
// the caller keeps whatever program it was drawing with (hot reload relies
// on this). Compiler messages are mapped back to files and lines through the
// source map that gl/glsl_include.h keeps.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <epoxy/gl.h>

#include "gl/gl_objects.h"
#include "gl/glsl_include.h"

namespace sp::gl {

struct Diagnostic {
    std::string file;
    int line = 0;         // 0 when the driver named no line (link errors)
    std::string message;
    std::string source_line;  // the offending line of the file, when known

    std::string format() const;  // "file:line: message"
};

struct StageSource {
    GLenum stage;          // GL_VERTEX_SHADER, GL_GEOMETRY_SHADER, GL_FRAGMENT_SHADER
    ShaderSource source;
};

struct BuildResult {
    std::optional<Program> program;
    std::vector<Diagnostic> diagnostics;  // errors when !program; warnings otherwise
};

BuildResult buildProgram(const std::vector<StageSource>& stages, const std::string& label);

// Parses a driver's info log (Mesa "0:12(5): error: ...", NVIDIA "0(12) : error ...")
// and maps its line numbers through `source` (null: link log, no lines).
std::vector<Diagnostic> parseInfoLog(const std::string& log, const ShaderSource* source,
                                     const std::string& fallback_file);

}  // namespace sp::gl
