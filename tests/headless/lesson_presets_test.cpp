// The z-buffer chapter's presets show what their descriptions say: measured
// as properties of the pictures (colours present or absent, counted).
#include <set>
#include <tuple>

#include <gtest/gtest.h>

#include "test_support.h"

namespace sp::test {
namespace {

Image renderPreset(const std::string& name, const std::vector<std::string>& extra = {}) {
    const std::string out = scratchDir("lessons") + "/" + name + std::to_string(extra.size()) + ".png";
    std::vector<std::string> args = {"--headless", "--preset", sourceDir() + "/presets/" + name + ".toml", "--out", out,
                                     "--width", "320", "--height", "180"};
    args.insert(args.end(), extra.begin(), extra.end());
    RunResult r = runPlayground(args);
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
    return loadPng(out);
}

// Pixels whose colour is mostly `channel` (0 red, 1 green, 2 blue).
int dominant(const Image& img, int channel) {
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            glm::vec3 c = img.at(x, y);
            if (c[channel] > 0.15f && c[channel] > 1.8f * c[(channel + 1) % 3] && c[channel] > 1.8f * c[(channel + 2) % 3]) ++n;
        }
    return n;
}

// Colours in steps of 8/255: rounding in the interpolation of equal normals stays within one step.
size_t distinctColours(const Image& img) {
    std::set<std::tuple<int, int, int>> colours;
    for (size_t i = 0; i + 2 < img.rgb.size(); i += 3)
        colours.insert({(img.rgb[i] + 4) / 8, (img.rgb[i + 1] + 4) / 8, (img.rgb[i + 2] + 4) / 8});
    return colours.size();
}

int differingPixels(const Image& a, const Image& b) {
    int n = 0;
    for (size_t i = 0; i + 2 < a.rgb.size() && i + 2 < b.rgb.size(); i += 3)
        n += a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2];
    return n;
}

TEST(LessonPresets, ZFightingShowsStripesWithATinyNearPlaneAndNoneWithAFarOne) {
    Image fight = renderPreset("z_fighting_near_0001"), calm = renderPreset("z_fighting_near_05");
    // The red plane is above the green one: where the buffer can tell them apart, red wins.
    EXPECT_GT(dominant(fight, 1), 2000) << "green shows through the red plane in stripes";
    EXPECT_GT(dominant(fight, 0), 2000);
    EXPECT_EQ(dominant(calm, 1), 0) << "near = 0.5: the red plane wins everywhere";
    EXPECT_GT(dominant(calm, 0), 20000);
}

TEST(LessonPresets, TurningTheDepthTestOffLetsTheDrawOrderDecide) {
    Image on = renderPreset("zbuffer_occlusion"), off = renderPreset("zbuffer_draw_order");
    EXPECT_GT(differingPixels(on, off), 1000);
    // The ring is drawn last: without the test its yellow covers more of the picture.
    auto yellow = [](const Image& img) {
        int n = 0;
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) {
                glm::vec3 c = img.at(x, y);
                n += c.r > 0.3f && c.g > 0.6f * c.r && c.b < 0.5f * c.g;
            }
        return n;
    };
    EXPECT_GT(yellow(off), yellow(on));
}

TEST(LessonPresets, The24VertexCubeHasOneNormalPerFaceAndThe8VertexCubeDoesNot) {
    // In the normals view a face with one normal is one colour: three faces show, three colours
    // and the background; the 8-vertex cube's interpolated normals give hundreds.
    Image sharp = renderPreset("cube_24_vertices", {"--set", "debug.view=normals"});
    Image round = renderPreset("cube_8_vertices", {"--set", "debug.view=normals"});
    EXPECT_LE(distinctColours(sharp), 8u);  // 3 faces + background, each within a step or two
    EXPECT_GT(distinctColours(round), 100u);
    // Welding the 24 vertices rounds that cube too.
    Image welded = renderPreset("cube_24_vertices", {"--set", "debug.view=normals", "--set", "mesh.weld=true"});
    EXPECT_GT(distinctColours(welded), 100u);
}

TEST(LessonPresets, CullingHidesTheInsideOfTheOpenBox) {
    Image on = renderPreset("backface_culling_on"), off = renderPreset("backface_culling_off");
    const glm::vec3 bg = on.at(2, 2);
    auto covered = [&](const Image& img) {
        int n = 0;
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) n += glm::length(img.at(x, y) - bg) > 0.01f;
        return n;
    };
    EXPECT_GT(covered(off), covered(on) * 2) << "the inside walls show only without culling";
    // Issue #24: the inside is told apart: [debug] show_backfaces paints the back faces in backface_color
    // (0.85, 0.2, 0.75), and only them: none of it with culling on, or with the key off.
    auto backfaces = [](const Image& img) {
        int n = 0;
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) n += glm::length(img.at(x, y) - glm::vec3(0.85f, 0.2f, 0.75f)) < 0.02f;
        return n;
    };
    EXPECT_GT(backfaces(off), covered(off) / 4) << "the inside walls are the back faces' colour";
    EXPECT_EQ(backfaces(renderPreset("backface_culling_off", {"--set", "debug.show_backfaces=false"})), 0);
    EXPECT_EQ(backfaces(renderPreset("backface_culling_off", {"--set", "shading.cull_backfaces=true"})), 0);
}

TEST(LessonPresets, FlatGouraudAndPhongDifferSideBySide) {
    Image img = renderPreset("shading_models_side_by_side");
    // The flat sphere (left third) has few colours, one per facet; Phong's (right third) has many.
    auto coloursIn = [&](int x0, int x1) {
        std::set<std::tuple<uint8_t, uint8_t, uint8_t>> c;
        for (int y = 0; y < img.height; ++y)
            for (int x = x0; x < x1; ++x) {
                const size_t i = (size_t(y) * size_t(img.width) + size_t(x)) * 3;
                c.insert({img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]});
            }
        return c.size();
    };
    EXPECT_LT(coloursIn(0, 100), coloursIn(220, 320) / 2);
}

TEST(LessonPresets, TheForestIsAThousandTrees) {
    Image one = renderPreset("forest_instances", {"--set", "objects.trees.instances.count=[1,1,1]"});
    Image forest = renderPreset("forest_instances");
    EXPECT_GT(differingPixels(one, forest), 320 * 180 / 4);
}

}  // namespace
}  // namespace sp::test

namespace sp::test {
namespace {

// Issue #24: docs/lessons.md is generated from presets/lessons.txt (--print-lessons) and must be what
// the list and its presets say now; the path runs in the notes' order.
TEST(Lessons, TheDocIsGeneratedFromTheList) {
    RunResult r = runPlayground({"--print-lessons"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, readText(sourceDir() + "/docs/lessons.md"))
        << "docs/lessons.md is stale: run `playground --print-lessons > docs/lessons.md`";
    const char* chapters[] = {"Overview", "Triangle meshes", "Transformations", "Shaders and uniforms",
                              "The pipeline and projection", "Rasterization and the depth buffer", "Illumination and shading",
                              "Meshes and normals", "Textures", "Advanced texture effects"};
    size_t at = 0;
    for (int i = 0; i < 10; ++i) {
        const std::string heading = "## " + std::to_string(i + 1) + ". " + chapters[i] + "\n";
        const size_t found = r.out.find(heading, at);
        ASSERT_NE(found, std::string::npos) << "chapter " << i + 1 << " is not " << chapters[i] << " in the notes' order";
        at = found;
    }
    // The presets that were in no lesson have one now.
    for (const char* p : {"`wireframe`", "`normal_lines`", "`specular_map`", "`custom_shader`"})
        EXPECT_NE(r.out.find(p), std::string::npos) << p;
}

}  // namespace
}  // namespace sp::test
