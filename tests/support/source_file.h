// A source-tree file's whole text, for the tests that read the project's own files (the layers, the
// function lengths, the uniform table against the shaders and docs, the panels' keys). "" when absent.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace sp::test {

inline std::string readSourceFile(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace sp::test
