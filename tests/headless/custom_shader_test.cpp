// Custom shaders headless: [uniforms] values and `// ui:` defaults reach the
// shader; annotations parse; a missing custom shader is bad input.
#include <gtest/gtest.h>

#include "render/program_cache.h"
#include "test_support.h"

namespace sp::test {
namespace {

std::string project() {
    std::string dir = scratchDir("custom_shader");
    writeFile(dir, "flat.vert",
              "#version 330 core\nlayout(location = 0) in vec3 position;\nuniform mat4 model, view, projection;\n"
              "void main() { gl_Position = projection * view * model * vec4(position, 1.0); }\n");
    writeFile(dir, "paint.frag",
              "#version 330 core\n"
              "uniform vec3 paint;   // ui: 0 1 0.25 0.5 0.75 color\n"
              "uniform float gain;   // ui: 0 2 1\n"
              "uniform bool invert;  // ui: 0 1 0\n"
              "layout(location = 0) out vec4 FragColor;\n"
              "void main() { vec3 c = paint * gain; FragColor = vec4(invert ? 1.0 - c : c, 1.0); }\n");
    return dir;
}

const char* kPreset = "[mesh]\nsource = \"quad\"\n[camera]\nposition = [0, 0, 1.5]\n[output]\nwidth = 64\nheight = 64\n"
                      "[shading]\nmodel = \"custom\"\nvertex = \"flat.vert\"\nfragment = \"paint.frag\"\n";

glm::vec3 renderCentre(const std::string& name, const std::string& extra) {
    std::string dir = project();
    std::string preset = writeFile(dir, name + ".toml", std::string(kPreset) + extra);
    RunResult r = runPlayground({"--headless", "--preset", preset, "--out", dir + "/" + name + ".png"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    Image img = loadPng(dir + "/" + name + ".png");
    return img.empty() ? glm::vec3(-1) : img.at(32, 32);
}

void expectColour(const glm::vec3& got, const glm::vec3& want) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], 1.5f / 255.0f) << "channel " << i;
}

TEST(CustomShader, AnnotationDefaultsApplyWithoutUniforms) {
    expectColour(renderCentre("defaults", ""), {0.25f, 0.5f, 0.75f});
}

TEST(CustomShader, PresetUniformsReachTheShader) {
    expectColour(renderCentre("values", "[uniforms]\npaint = [0.8, 0.4, 0.2]\ngain = 0.5\n"), {0.4f, 0.2f, 0.1f});
    expectColour(renderCentre("bool", "[uniforms]\ninvert = true\n"), {0.75f, 0.5f, 0.25f});
}

TEST(CustomShader, MissingShaderFileIsBadInput) {
    std::string dir = project();
    std::string preset = writeFile(dir, "missing.toml",
                                   "[shading]\nmodel = \"custom\"\nvertex = \"flat.vert\"\nfragment = \"nope.frag\"\n");
    RunResult r = runPlayground({"--headless", "--preset", preset, "--out", dir + "/missing.png"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("nope.frag"), std::string::npos) << r.err;
}

TEST(CustomShader, CustomModelNeedsBothFiles) {
    std::string dir = project();
    std::string preset = writeFile(dir, "incomplete.toml", "[shading]\nmodel = \"custom\"\nvertex = \"flat.vert\"\n");
    RunResult r = runPlayground({"--headless", "--preset", preset, "--out", dir + "/x.png"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("shading.fragment"), std::string::npos) << r.err;
}

TEST(CustomShader, AnnotationsParse) {
    auto notes = parseUniformAnnotations(
        "uniform float wave; // ui: 0 2 0.5\nuniform vec3 tint;  //ui: 0 1 1 0.5 0 colour\nuniform float plain;\n");
    ASSERT_EQ(notes.size(), 2u);
    EXPECT_EQ(notes["wave"].min, 0.0f);
    EXPECT_EQ(notes["wave"].max, 2.0f);
    ASSERT_EQ(notes["wave"].defaults.size(), 1u);
    EXPECT_EQ(notes["wave"].defaults[0], 0.5f);
    EXPECT_TRUE(notes["tint"].color);
    EXPECT_EQ(notes["tint"].defaults.size(), 3u);
}

}  // namespace
}  // namespace sp::test
