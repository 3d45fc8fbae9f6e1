// Fuzz target: the GLSL include expander and the `// ui:` annotation parser.
// The input is written as a shader file (it may include itself, or files
// that do not exist) and expanded as the program would.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

#include "gl/glsl_include.h"
#include "render/program_cache.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const std::string dir = [] {
        char tmpl[] = "/tmp/sp-fuzz-glsl-XXXXXX";
        const char* d = ::mkdtemp(tmpl);
        std::ofstream(std::string(d) + "/lib.glsl") << "float lib_value;\n#include \"main.frag\"\n";
        return std::string(d);
    }();
    const std::string text(reinterpret_cast<const char*>(data), size);
    std::ofstream(dir + "/main.frag", std::ios::binary | std::ios::trunc) << text;
    try {
        sp::ShaderSource s = sp::expandShaderFile(dir + "/main.frag", {"#define FUZZ 1"}, {dir});
        for (int line = 0; line <= int(s.line_map.size()) + 1; line += 1 + int(s.line_map.size() / 16)) {
            s.locate(line);
            s.lineText(line);
        }
    } catch (const sp::IncludeError&) {
    }
    sp::parseUniformAnnotations(text);
    return 0;
}
