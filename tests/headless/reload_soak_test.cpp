// Soak: 1,000 rebuilds of a program whose file keeps changing, as live reload
// does. Resident memory stays flat and no GL program or shader is left behind.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "platform/egl_context.h"
#include "render/offscreen_target.h"
#include "render/program_cache.h"

namespace sp {
namespace {

namespace fs = std::filesystem;

long residentKiB() {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
    return -1;
}

TEST(ReloadSoak, ThousandRebuildsLeakNothing) {
    // Measure our code, not Mesa's on-disk shader cache.
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
    EglContext context;
    const std::string dir = std::string(SP_TEST_OUTPUT_DIR) + "/soak";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string vert = dir + "/soak.vert", frag = dir + "/soak.frag";
    std::ofstream(vert) << "#version 330 core\nlayout(location = 0) in vec3 position;\n"
                           "void main() { gl_Position = vec4(position, 1.0); }\n";
    auto writeFrag = [&](int i, bool broken) {
        std::ofstream out(frag);
        out << "#version 330 core\n#include \"lighting.glsl\"\nlayout(location = 0) out vec4 FragColor;\n"
            << "uniform float gain; // ui: 0 2 1\n"
            << "void main() { FragColor = vec4(gain * " << (i % 97) / 97.0 << ", 0.0, 0.0, 1.0)"
            << (broken ? " + nope" : "") << "; }\n";
    };
    ProgramCache cache(std::string(SP_SOURCE_DIR) + "/shaders");
    ProgramVariant v;
    v.kind = ProgramKind::Custom;
    v.vertex_path = vert;
    v.fragment_path = frag;
    writeFrag(0, false);
    ASSERT_NE(cache.get(v), nullptr);

    // Drawing with each program: Mesa compiles the machine code at the first draw.
    OffscreenTarget target(8, 8, 0);
    gl::VertexArray vao = gl::makeVertexArray("soak");
    auto rebuild = [&](int i) {
        writeFrag(i, i % 10 == 5);  // every tenth save is broken: the old program stays
        ASSERT_EQ(cache.rebuildUsing({frag}), 1);
        std::vector<gl::Diagnostic> errors;
        const CachedProgram* p = cache.get(v, &errors);
        ASSERT_NE(p, nullptr) << "the last good program must survive";
        EXPECT_EQ(errors.empty(), i % 10 != 5);
        target.bind();
        glUseProgram(p->id());
        glBindVertexArray(vao.id());
        glDrawArrays(GL_POINTS, 0, 1);
        glFlush();
    };
    for (int i = 1; i <= 100; ++i) rebuild(i);
    const long warm = residentKiB();
    for (int i = 101; i <= 1000; ++i) rebuild(i);
    const long after = residentKiB();
    RecordProperty("rss_warm_kib", int(warm));
    RecordProperty("rss_after_kib", int(after));
    // 900 rebuilds: flat within 4 MiB (about 4.5 KiB per rebuild would be a leak of every program). Under
    // AddressSanitizer its quarantine of freed blocks and its shadow memory grow RSS by themselves (4.2 MiB
    // seen in CI at -O1): 16 MiB there; the normal build's run of this test holds the 4 MiB line.
#ifdef SP_SANITIZER_BUILD
    constexpr long kFlatKiB = 16384;
#else
    constexpr long kFlatKiB = 4096;
#endif
    EXPECT_LT(after - warm, kFlatKiB) << "RSS grew from " << warm << " to " << after << " KiB";

    int programs = 0, shaders = 0;
    for (GLuint id = 1; id < 20000; ++id) {
        programs += glIsProgram(id) ? 1 : 0;
        shaders += glIsShader(id) ? 1 : 0;
    }
    glFinish();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(programs, 1) << "one cache entry, one program";
    EXPECT_EQ(shaders, 0) << "shaders are deleted once linked";
    EXPECT_EQ(cache.builds(), 1001u);
}

}  // namespace
}  // namespace sp
