// The renderer with a real (EGL) context: objects that name the same mesh or
// texture file share one GPU copy, live reload of that file reaches every
// object using it, and a click's pick reads the object (or light marker) drawn
// at that pixel.
#include <filesystem>
#include <chrono>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "platform/egl_context.h"
#include "render/offscreen_target.h"
#include "render/renderer.h"
#include "scene/preset.h"

namespace sp {
namespace {

namespace fs = std::filesystem;

struct RenderFixture : ::testing::Test {
    EglContext context;
    // A folder per test: CTest runs these tests two at a time, and one shared folder was emptied by
    // one test while the other read its files.
    std::string dir = [] {
        std::string d = std::string(SP_TEST_OUTPUT_DIR) + "/render_objects/" +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name();
        fs::remove_all(d);
        fs::create_directories(d);
        return d;
    }();
    Renderer renderer{{std::string(SP_SOURCE_DIR) + "/shaders", std::string(SP_SOURCE_DIR) + "/assets"}};

    void write(const std::string& name, const std::string& text) { std::ofstream(dir + "/" + name) << text; }
};

const char* kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
const char* kTwoTriangles = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n";

TEST_F(RenderFixture, ObjectsNamingOneFileShareOneMeshAndOneTexture) {
    write("tri.obj", kTriangle);
    std::string text;
    for (int i = 0; i < 10; ++i)
        text += "[[objects]]\n[objects.mesh]\nsource = \"tri.obj\"\n[objects.texture]\ndiffuse = \"checker\"\n"
                "[objects.transform]\ntranslate = [" + std::to_string(i) + ", 0, 0]\n";
    text += "[[objects]]\n[objects.mesh]\nsource = \"cube\"\n";
    Scene s = loadPresetFromString(text, dir + "/p.toml");
    PrepareReport r = renderer.prepare(s, dir);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(renderer.meshesLoaded(), 2u);    // tri.obj once, the cube once
    EXPECT_EQ(renderer.texturesLoaded(), 1u);  // the checker once
    EXPECT_EQ(renderer.stats(3).triangles, 1u);
    EXPECT_EQ(renderer.stats(10).triangles, 12u);

    // The file changes: every object using it gets the new mesh at the next prepare.
    write("tri.obj", kTwoTriangles);
    EXPECT_TRUE(renderer.reloadChanged({fs::path(dir + "/tri.obj").lexically_normal().string()}));
    ASSERT_TRUE(renderer.prepare(s, dir).ok());
    for (size_t i = 0; i < 10; ++i) EXPECT_EQ(renderer.stats(i).triangles, 2u) << i;
    EXPECT_EQ(renderer.meshesLoaded(), 2u);

    // An object that stops using a mesh lets it go once none does.
    for (size_t i = 0; i < 10; ++i) s.objects[i].mesh.source = "cube";
    ASSERT_TRUE(renderer.prepare(s, dir).ok());
    EXPECT_EQ(renderer.meshesLoaded(), 1u);
}

TEST_F(RenderFixture, ABrokenMeshOfOneObjectIsReportedOnceByItsKey) {
    std::string text = "[[objects]]\n[objects.mesh]\nsource = \"cube\"\n";
    for (int i = 0; i < 3; ++i) text += "[[objects]]\n[objects.mesh]\nsource = \"missing.obj\"\n";
    Scene s = loadPresetFromString(text, dir + "/p.toml");
    PrepareReport r = renderer.prepare(s, dir);
    ASSERT_EQ(r.asset_errors.size(), 3u);
    EXPECT_EQ(r.asset_errors[0].key, "objects.1.mesh.source");
    EXPECT_EQ(r.asset_errors[2].key, "objects.3.mesh.source");
    EXPECT_EQ(renderer.stats(0).triangles, 12u);
}

// The colour at the centre of a 32x32 frame of `s`.
glm::vec3 centre(Renderer& renderer, const Scene& s) {
    OffscreenTarget target(32, 32, 0);
    target.bind();
    renderer.draw(s, FrameInput{32, 32, 0.0, 0});
    std::vector<uint8_t> rgb = target.readRgb();
    const size_t i = (16 * 32 + 16) * 3;
    return glm::vec3(rgb[i], rgb[i + 1], rgb[i + 2]) / 255.0f;
}

const char* kFacingQuad = "mtllib q.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nusemtl M\nf 1 2 3 4\n";
const char* kAmbientOnlyQuad = "[mesh]\nsource = \"q.obj\"\n[material]\nambient = 1.0\ndiffuse = 0.0\nspecular = 0.0\n"
                               "[camera]\nposition = [0, 0, 3]\n";

TEST_F(RenderFixture, EditingAModelsMaterialLibraryReloadsIt) {
    write("q.mtl", "newmtl M\nKd 1 0 0\n");
    write("q.obj", kFacingQuad);
    Scene s = loadPresetFromString(kAmbientOnlyQuad, dir + "/p.toml");
    ASSERT_TRUE(renderer.prepare(s, dir).ok());
    EXPECT_NEAR(centre(renderer, s).r, 1.0f, 0.01f);
    const std::string mtl = fs::path(dir + "/q.mtl").lexically_normal().string();
    EXPECT_TRUE(renderer.watchedFiles().count(mtl)) << "the MTL is not watched";
    write("q.mtl", "newmtl M\nKd 0 1 0\n");
    EXPECT_TRUE(renderer.reloadChanged({mtl}));
    ASSERT_TRUE(renderer.prepare(s, dir).ok());
    const glm::vec3 c = centre(renderer, s);
    EXPECT_NEAR(c.r, 0.0f, 0.01f);
    EXPECT_NEAR(c.g, 1.0f, 0.01f);
}

TEST_F(RenderFixture, BackgroundLoadsKeepTheLastMeshUntilReadyAndCancelKeepsIt) {
    write("q.mtl", "newmtl M\nKd 1 0 0\n");
    write("q.obj", kFacingQuad);
    renderer.setAsyncLoads(true);
    Scene s = loadPresetFromString(kAmbientOnlyQuad, dir + "/p.toml");
    s.objects[0].mesh.source = "cube";  // a built-in loads at once
    ASSERT_TRUE(renderer.prepare(s, dir).ok());
    EXPECT_EQ(renderer.stats(0).triangles, 12u);
    s.objects[0].mesh.source = "q.obj";
    PrepareReport r = renderer.prepare(s, dir);
    EXPECT_TRUE(r.loading);
    EXPECT_EQ(renderer.stats(0).triangles, 12u);  // still the cube
    EXPECT_EQ(renderer.drawnMesh(0)->source, "cube");
    // Polled as the window does each frame, until it is ready.
    bool ready = false;
    for (int i = 0; i < 2000 && !ready; ++i) {
        ready = renderer.pollLoads();
        if (!ready) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_TRUE(ready);
    ASSERT_TRUE(renderer.prepare(s, dir).ok());
    EXPECT_EQ(renderer.stats(0).triangles, 2u);
    EXPECT_FALSE(renderer.loading().active);
    EXPECT_NEAR(centre(renderer, s).r, 1.0f, 0.01f);

    // A cancelled load: the quad stays, and the load is not started again until asked (F5).
    write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    s.objects[0].mesh.source = "tri.obj";
    EXPECT_TRUE(renderer.prepare(s, dir).loading);
    renderer.cancelLoads();
    EXPECT_FALSE(renderer.loading().active);
    // Its thread ends (the child killed, or done and dropped) and the next poll reaps it.
    bool reaped = false;
    for (int i = 0; i < 2000 && !reaped; ++i) {
        reaped = renderer.pollLoads();
        if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    EXPECT_TRUE(reaped);
    r = renderer.prepare(s, dir);
    EXPECT_FALSE(r.loading);
    EXPECT_EQ(renderer.stats(0).triangles, 2u);
    bool said = false;
    for (const auto& w : r.warnings) said |= w.find("was cancelled") != std::string::npos;
    EXPECT_TRUE(said);
}

TEST_F(RenderFixture, ALoadDroppedAndAskedForAgainLoads) {
    write("x.obj", kTwoTriangles);
    renderer.setAsyncLoads(true);
    Scene s = loadPresetFromString("[mesh]\nsource = \"x.obj\"\n", dir + "/p.toml");
    EXPECT_TRUE(renderer.prepare(s, dir).loading);
    s.objects[0].mesh.source = "cube";  // the load is dropped
    EXPECT_FALSE(renderer.prepare(s, dir).loading);
    s.objects[0].mesh.source = "x.obj";  // and asked for again
    EXPECT_TRUE(renderer.prepare(s, dir).loading);
    bool ready = false;
    for (int i = 0; i < 2000 && !ready; ++i) {
        ready = renderer.pollLoads() && !renderer.loading().active;
        if (!ready) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_TRUE(ready);
    PrepareReport r = renderer.prepare(s, dir);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(renderer.stats(0).triangles, 2u);
    for (const auto& w : r.warnings) EXPECT_EQ(w.find("cancelled"), std::string::npos) << w;
}

TEST_F(RenderFixture, PickReadsTheObjectOrLightMarkerAtThePixel) {
    Scene s = loadPresetFromString(R"(
[camera]
projection = "orthographic"
ortho_height = 4
[debug]
show_lights = true
[[lights]]
position = [0, 1.5, 0.5]
[[objects]]
name = "back"
[objects.mesh]
source = "quad"
[objects.transform]
translate = [0, 0, -1]
scale = [1.5, 1.5, 1]
[[objects]]
name = "front"
[objects.mesh]
source = "quad"
[objects.transform]
translate = [0.5, 0, 0]
scale = [0.5, 0.5, 1]
[[objects]]
name = "hidden"
visible = false
[objects.mesh]
source = "quad"
[objects.transform]
translate = [-0.5, 0, 1]
scale = [0.4, 0.4, 1]
)", dir + "/p.toml");
    renderer.enableProgramTrials(2.0);  // as the window does: the ID program is tried first
    ASSERT_TRUE(renderer.prepare(s, dir).ok());
    OffscreenTarget target(100, 100, 0);
    target.bind();
    const FrameInput frame{100, 100, 0.0, 0};
    // 25 pixels per world unit, the origin at (50, 50), y up.
    EXPECT_EQ(renderer.pick(s, frame, 62, 50).object, 1);   // x = 0.5: the front quad over the back one
    EXPECT_EQ(renderer.pick(s, frame, 30, 50).object, 0);   // x = -0.8: the back quad (the hidden one is not drawn)
    EXPECT_EQ(renderer.pick(s, frame, 38, 50).object, 0);   // where the hidden quad would be
    EXPECT_EQ(renderer.pick(s, frame, 2, 2).object, -1);    // the background
    PickResult light = renderer.pick(s, frame, 50, 87);     // the light's marker at y = 1.5
    EXPECT_EQ(light.light, 0);
    EXPECT_EQ(light.object, -1);
    // The marker is drawn in the light's colour; pick() left the target bound.
    GLint bound_before = 0, bound_after = 0;
    target.bind();
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound_before);
    (void)renderer.pick(s, frame, 50, 50);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound_after);
    EXPECT_EQ(bound_after, bound_before);
    renderer.draw(s, frame);
    {
        GLenum e = glGetError();
        EXPECT_EQ(e, GLenum(GL_NO_ERROR));
    }
    auto rgb = target.readRgb();
    const size_t at = (size_t(100 - 1 - 87) * 100 + 50) * 3;
    const size_t centre = (size_t(50) * 100 + 62) * 3;
    EXPECT_GT(int(rgb[centre]) + rgb[centre + 1] + rgb[centre + 2], 100) << "the front quad is drawn";
    EXPECT_GT(rgb[at], 240);
    EXPECT_GT(rgb[at + 1], 240);
    EXPECT_GT(rgb[at + 2], 240);
}

}  // namespace
}  // namespace sp
