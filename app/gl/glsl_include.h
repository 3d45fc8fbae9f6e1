// GLSL `#include "file"` expansion with a line map.
//
// GL has no include; we splice files and keep a source map from each line of
// the spliced text back to its file and line, so that a compiler message
// `0:LINE(COL): ...` names the right file and line. (A `#line L FILE` directive
// cannot do it: Mesa keeps the line but ignores the file number.) Includes
// resolve relative to the including file; a cycle or a missing file is an
// error naming the file and line of the `#include`.
//
// User text is hostile input: every file is read only if it is a regular file,
// and the main file with everything it includes (each time it is included)
// counts against one cap of kMaxTextFileBytes; includes nest at most
// kMaxIncludeDepth deep; lines are parsed by a linear scanner; and an include
// must resolve (after symlinks) inside the main file's folder or one of the
// library folders: `#include "/etc/passwd"` or "../../x" is refused with
// `file:line: include outside the allowed folders`.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace sp {

struct SourceLocation {
    std::string file;
    int line = 0;  // 0: a line the expander added (the defines)
};

struct ShaderSource {
    std::string text;                     // ready for glShaderSource
    std::vector<std::string> files;       // every file spliced in, the main one first
    std::vector<SourceLocation> line_map; // [n - 1]: where line n of `text` came from

    // Where line `line` of the spliced text came from; {files[0], line} if unknown.
    SourceLocation locate(int line) const;
    // Line `line` of the spliced text itself (what the compiler saw), "" if none.
    std::string lineText(int line) const;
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

constexpr int kMaxIncludeDepth = 32;

// Reads `path`, expands its includes, and puts `defines` (lines such as
// "#define NUM_LIGHTS 2") right after its `#version` line. An include is
// looked up beside the including file, then in each of `library_dirs` (the
// shader folder, so a custom shader can include "lighting.glsl"). Every file
// it reads or fails to find is added to `touched`, when given, so a watcher
// can rebuild when a missing file appears.
ShaderSource expandShaderFile(const std::string& path, const std::vector<std::string>& defines,
                              const std::vector<std::string>& library_dirs = {},
                              std::vector<std::string>* touched = nullptr);

}  // namespace sp
