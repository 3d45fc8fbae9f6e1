// The window behaves as desktop tools do: closing with unsaved changes asks (save / discard / cancel),
// the window's size, docking and last preset are remembered, and docked panels leave the view to the scene.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "window_driver.h"

namespace sp::test {
namespace {

namespace fs = std::filesystem;

std::string readAll(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// A preset of its own per test: the prompt saves into it.
std::string freshPreset(const std::string& name) {
    const std::string dir = scratchDir("window_desktop");
    return writeFile(dir, name, "title = \"Sphere\"\n[mesh]\nsource = \"sphere\"\nresolution = 16\n"
                                "[shading]\nmodel = \"phong\"\n");
}

TEST(Desktop, EscapeWithUnsavedChangesAsksAndCancelKeepsTheWindow) {
    const std::string preset = freshPreset("cancel.toml");
    const std::string before = readAll(preset);
    PlaygroundWindow w({"--preset", preset});
    ASSERT_TRUE(w.ok()) << w.readLog();
    w.key("1");  // flat: an unsaved change
    settle();
    w.key("Escape");
    settle(1.0);
    ASSERT_TRUE(w.running()) << "Esc with unsaved changes closed the window:\n" << w.readLog();
    EXPECT_NE(w.readLog().find("unsaved changes to " + preset + " (shading.model)"), std::string::npos) << w.readLog();
    // The prompt is drawn in the middle of the window: its title bar (ImGui's active title colour).
    Image photo = w.photograph();
    int title = 0;
    for (int y = photo.height / 2 - 80; y < photo.height / 2; ++y)
        for (int x = photo.width / 2 - 150; x < photo.width / 2 + 150; ++x) {
            glm::vec3 c = photo.at(x, y);
            title += (c.b > 0.4f && c.r < 0.25f && c.g > 0.2f && c.g < 0.45f) ? 1 : 0;
        }
    EXPECT_GT(title, 500) << "no prompt in the middle of the window";
    w.key("Escape");  // cancel
    settle(1.0);
    EXPECT_TRUE(w.running()) << w.readLog();
    EXPECT_EQ(w.close(20.0, "d"), 0) << w.readLog();  // asks again; discard
    EXPECT_EQ(readAll(preset), before) << "discard wrote the preset";
}

TEST(Desktop, SaveInThePromptWritesThePresetAndCloses) {
    const std::string preset = freshPreset("save.toml");
    PlaygroundWindow w({"--preset", preset, "--hide-ui"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    w.key("2");  // Gouraud
    settle();
    EXPECT_EQ(w.close(20.0, "s"), 0) << w.readLog();
    EXPECT_NE(readAll(preset).find("model = 'gouraud'"), std::string::npos) << readAll(preset);
}

TEST(Desktop, NothingChangedClosesWithoutAsking) {
    const std::string preset = freshPreset("unchanged.toml");
    PlaygroundWindow w({"--preset", preset});
    ASSERT_TRUE(w.ok()) << w.readLog();
    w.drag(640, 360, 80, 0);  // orbiting is looking, not editing
    settle();
    EXPECT_EQ(w.close(20.0, ""), 0) << w.readLog();
    EXPECT_EQ(w.readLog().find("unsaved changes"), std::string::npos) << w.readLog();
}

TEST(Desktop, TheWindowRemembersItsSizeDockingAndLastPreset) {
    const std::string config = scratchDir("window_desktop") + "/config_remember";
    fs::remove_all(config);
    const std::string preset = freshPreset("remembered.toml");
    {
        PlaygroundWindow w({"--preset", preset}, config);
        ASSERT_TRUE(w.ok()) << w.readLog();
        w.resize(960, 600);
        w.key("d");  // docked
        settle();
        ASSERT_EQ(w.close(), 0) << w.readLog();
    }
    const std::string saved = readAll(config + "/shader-playground/window.toml");
    EXPECT_NE(saved.find("width = 960"), std::string::npos) << saved;
    EXPECT_NE(saved.find("height = 600"), std::string::npos) << saved;
    EXPECT_NE(saved.find("docked = true"), std::string::npos) << saved;
    EXPECT_NE(saved.find(preset), std::string::npos) << saved;
    // No --preset: the last one, at the remembered size, docked.
    PlaygroundWindow w({}, config);
    ASSERT_TRUE(w.ok()) << w.readLog();
    settle();
    EXPECT_NE(w.readLog().find("opening the last preset, " + preset), std::string::npos) << w.readLog();
    Image photo = w.photograph();
    EXPECT_EQ(photo.width, 960);
    EXPECT_EQ(photo.height, 600);
    EXPECT_EQ(w.close(), 0) << w.readLog();
}

TEST(Desktop, AMalformedWindowFileIsTheDefaultsWithAMessage) {
    const std::string config = scratchDir("window_desktop") + "/config_malformed";
    fs::remove_all(config);
    fs::create_directories(config + "/shader-playground");
    writeFile(config + "/shader-playground", "window.toml", "[window]\nwidth = 99999999\n");
    PlaygroundWindow w({"--preset", freshPreset("malformed.toml")}, config);
    ASSERT_TRUE(w.ok()) << w.readLog();
    EXPECT_NE(w.readLog().find("window.toml:2: window.width must be an integer in [200, 16384]"), std::string::npos)
        << w.readLog();
    EXPECT_EQ(w.photograph().width, 1280);
    EXPECT_EQ(w.close(), 0) << w.readLog();
}

// Docked, the panels are a column at the left and the 3D view is what is left: the --screenshot is the view
// alone, and it is the headless render at the view's size with the preset's 16:9 framing kept, that is
// with the vertical field of view widened to tan(fov' / 2) = tan(fov / 2) x (16/9) / (view width / 720)
// (framedCamera, geometry/transforms.h).
TEST(Desktop, DockedPanelsLeaveTheViewToTheScene) {
    const std::string preset = freshPreset("docked.toml");
    const std::string shot = scratchDir("window_desktop") + "/docked_view.png";
    fs::remove(shot);
    PlaygroundWindow w({"--preset", preset, "--screenshot", shot});
    ASSERT_TRUE(w.ok()) << w.readLog();
    w.key("d");
    settle();
    Image photo = w.photograph();
    ASSERT_EQ(w.close(), 0) << w.readLog();
    Image view = loadPng(shot);
    ASSERT_FALSE(view.empty());
    EXPECT_LT(view.width, 1280 - 300) << "the view did not shrink";
    EXPECT_EQ(view.height, 720);
    const int column = 1280 - view.width;
    // The sphere's centre is the view's centre, right of the column.
    glm::vec3 centre = photo.at(column + view.width / 2, 360);
    EXPECT_GT(centre.r, 0.3f) << "no sphere in the middle of the view";
    // The headless render at the view's size is the view.
    const std::string out = scratchDir("window_desktop") + "/docked_headless.png";
    const double fov = 2.0 * std::atan(std::tan(glm::radians(50.0) / 2.0) * (1280.0 / 720.0) / (view.width / 720.0));
    char set_fov[64];
    std::snprintf(set_fov, sizeof set_fov, "camera.fov_y=%.6f", glm::degrees(fov));
    RunResult r = runPlayground({"--headless", "--preset", preset, "--out", out, "--width", std::to_string(view.width),
                                 "--height", "720", "--set", set_fov});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    Image ref = loadPng(out);
    int off = 0;
    for (int y = 0; y < view.height; ++y)
        for (int x = 0; x < view.width; ++x) {
            glm::vec3 d = glm::abs(view.at(x, y) - ref.at(x, y));
            off += std::max({d.r, d.g, d.b}) > 3.0f / 255.0f ? 1 : 0;
        }
    EXPECT_LE(off, view.width * view.height / 1000) << off << " pixels differ from the headless render";
}

}  // namespace
}  // namespace sp::test

namespace sp::test {
namespace {

// Issue #24: the docked view at projector scale keeps a lesson's framing. shading_models_side_by_side puts
// three spheres across a 16:9 frame; docked at --ui-scale 2 the view is about as tall as it is wide, and
// before the framing was kept it cut the flat and the Phong spheres at its sides.
TEST(Desktop, DockedAtScaleTwoALessonKeepsItsFraming) {
    const std::string shot = scratchDir("window_desktop") + "/docked_lesson.png";
    fs::remove(shot);
    PlaygroundWindow w({"--preset", sourceDir() + "/presets/shading_models_side_by_side.toml", "--ui-scale",
                        "2", "--screenshot", shot});
    ASSERT_TRUE(w.ok()) << w.readLog();
    settle();  // from scale 1.5 on the panels start docked
    ASSERT_EQ(w.close(), 0) << w.readLog();
    Image view = loadPng(shot);
    ASSERT_FALSE(view.empty());
    ASSERT_LT(view.width, view.height * 16 / 10) << "the view did not become narrower than 16:10";
    const glm::vec3 bg = view.at(view.width / 2, 2);  // the top row: background
    auto isBackground = [&](int x, int y) { return glm::all(glm::lessThan(glm::abs(view.at(x, y) - bg), glm::vec3(0.02f))); };
    // No sphere is cut by the view's left or right edge...
    for (int y = 0; y < view.height; ++y) {
        ASSERT_TRUE(isBackground(0, y)) << "the left edge cuts an object at y " << y;
        ASSERT_TRUE(isBackground(view.width - 1, y)) << "the right edge cuts an object at y " << y;
    }
    // ...and all three are there: a run of sphere pixels in each third of the middle row.
    for (int third = 0; third < 3; ++third) {
        int lit = 0;
        for (int x = third * view.width / 3; x < (third + 1) * view.width / 3; ++x) lit += isBackground(x, view.height / 2) ? 0 : 1;
        EXPECT_GT(lit, view.width / 12) << "no sphere in third " << third;
    }
}

}  // namespace
}  // namespace sp::test
