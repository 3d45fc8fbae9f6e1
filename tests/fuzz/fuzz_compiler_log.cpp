// Fuzz target: the compiler-log parser (Mesa and NVIDIA line formats),
// mapping line numbers through a source map.
#include <cstddef>
#include <cstdint>
#include <string>

#include "gl/shader_program.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const sp::ShaderSource source = [] {
        sp::ShaderSource s;
        s.text = "#version 330 core\n#define X 1\nfloat a;\nvoid main() {}\n";
        s.files = {"main.frag", "lib.glsl"};
        s.line_map = {{"main.frag", 1}, {"", 0}, {"lib.glsl", 1}, {"main.frag", 2}};
        return s;
    }();
    const std::string log(reinterpret_cast<const char*>(data), size);
    sp::gl::parseInfoLog(log, &source, "main.frag");
    sp::gl::parseInfoLog(log, nullptr, "program");
    return 0;
}
