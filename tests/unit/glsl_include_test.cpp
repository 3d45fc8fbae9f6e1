// #include expansion: files resolved relative to the includer, #line mapping, cycles.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "gl/shader_program.h"
#include "gl/glsl_include.h"

namespace sp {
namespace {

std::string dir() {
    std::string d = std::string(SP_TEST_OUTPUT_DIR) + "/glsl_include";
    std::filesystem::create_directories(d + "/lib");
    return d;
}

void put(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(GlslInclude, SplicesFilesWithASourceMap) {
    std::string d = dir();
    put(d + "/main.frag", "#version 330 core\n#include \"lib/a.glsl\"\nvoid main() {}\n");
    put(d + "/lib/a.glsl", "// a\n#include \"b.glsl\"\nfloat a;\n");
    put(d + "/lib/b.glsl", "float b;\n");
    ShaderSource s = expandShaderFile(d + "/main.frag", {"#define X 1"});
    ASSERT_EQ(s.files.size(), 3u);
    EXPECT_EQ(s.files[1], d + "/lib/a.glsl");
    EXPECT_EQ(s.files[2], d + "/lib/b.glsl");
    EXPECT_EQ(s.text, "#version 330 core\n#define X 1\n// a\nfloat b;\nfloat a;\nvoid main() {}\n");
    EXPECT_EQ(s.locate(1).line, 1);
    EXPECT_EQ(s.locate(2).line, 0);  // the define
    EXPECT_EQ(s.locate(4).file, d + "/lib/b.glsl");
    EXPECT_EQ(s.locate(4).line, 1);
    EXPECT_EQ(s.locate(5).file, d + "/lib/a.glsl");
    EXPECT_EQ(s.locate(5).line, 3);
    EXPECT_EQ(s.locate(6).file, d + "/main.frag");
    EXPECT_EQ(s.locate(6).line, 3);
}

TEST(GlslInclude, CycleIsAnErrorAtTheInclude) {
    std::string d = dir();
    put(d + "/c1.glsl", "#include \"c2.glsl\"\n");
    put(d + "/c2.glsl", "\n#include \"c1.glsl\"\n");
    put(d + "/cycle.frag", "#version 330 core\n#include \"c1.glsl\"\n");
    try {
        expandShaderFile(d + "/cycle.frag", {});
        FAIL() << "no error";
    } catch (const IncludeError& e) {
        EXPECT_EQ(e.file, d + "/c2.glsl");
        EXPECT_EQ(e.line, 2);
        EXPECT_NE(e.message.find("include cycle"), std::string::npos);
    }
}

TEST(GlslInclude, MissingIncludeNamesTheIncludingLine) {
    std::string d = dir();
    put(d + "/missing.frag", "#version 330 core\n\n#include \"nope.glsl\"\n");
    try {
        expandShaderFile(d + "/missing.frag", {});
        FAIL() << "no error";
    } catch (const IncludeError& e) {
        EXPECT_EQ(e.file, d + "/missing.frag");
        EXPECT_EQ(e.line, 3);
    }
}

TEST(GlslInclude, DriverMessagesMapBackToFiles) {
    ShaderSource src;
    src.files = {"main.frag", "lighting.glsl"};
    src.line_map = {{"main.frag", 1}, {"", 0}, {"lighting.glsl", 1}, {"lighting.glsl", 2}, {"main.frag", 3}};
    auto mesa = gl::parseInfoLog("0:4(12): error: `foo' undeclared\n", &src, "main.frag");
    ASSERT_EQ(mesa.size(), 1u);
    EXPECT_EQ(mesa[0].format(), "lighting.glsl:2: error: `foo' undeclared");
    auto nv = gl::parseInfoLog("0(5) : error C1008: undefined variable \"x\"\n", &src, "main.frag");
    ASSERT_EQ(nv.size(), 1u);
    EXPECT_EQ(nv[0].file, "main.frag");
    EXPECT_EQ(nv[0].line, 3);
}

}  // namespace
}  // namespace sp
