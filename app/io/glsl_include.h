// GLSL `#include "file"` expansion with a line map.
//
// GL has no include; we splice files and emit `#line LINE FILE_INDEX` at each
// boundary, so a compiler message `INDEX:LINE(COL): ...` names the right file
// and line. Includes resolve relative to the including file; a cycle or a
// missing file is an error naming the file and line of the `#include`.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace sp {

struct ShaderSource {
    std::string text;                // ready for glShaderSource
    std::vector<std::string> files;  // index = the source-string number used in #line
};

struct IncludeError : std::runtime_error {
    std::string file;
    int line;
    std::string message;
    IncludeError(std::string file_, int line_, std::string message_)
        : std::runtime_error(file_ + ":" + std::to_string(line_) + ": " + message_),
          file(std::move(file_)),
          line(line_),
          message(std::move(message_)) {}
};

// Reads `path`, expands its includes, and puts `defines` (lines such as
// "#define NUM_LIGHTS 2") right after its `#version` line.
ShaderSource expandShaderFile(const std::string& path, const std::vector<std::string>& defines);

}  // namespace sp
