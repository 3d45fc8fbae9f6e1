// The real window under Xvfb (tests/window/with_xvfb.sh starts it): what it
// shows against headless renders of the same scene, keys, and presets loaded
// and saved from the UI.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "window_driver.h"

namespace sp::test {
namespace {

namespace fs = std::filesystem;

// The window and headless mode run the same renderer on the same llvmpipe
// (GLX against EGL): at most 2/255 per channel on at most 0.1% of pixels.
struct Difference {
    double fraction = 1.0;  // of pixels off by more than the tolerance
    int worst = 255;
};

Difference compare(const Image& a, const Image& b, int tolerance = 2) {
    Difference d;
    if (a.width != b.width || a.height != b.height || a.empty()) return d;
    size_t off = 0;
    d.worst = 0;
    for (size_t i = 0; i < a.rgb.size(); i += 3) {
        int m = 0;
        for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(a.rgb[i + c]) - int(b.rgb[i + c])));
        d.worst = std::max(d.worst, m);
        off += m > tolerance ? 1 : 0;
    }
    d.fraction = double(off) / double(a.rgb.size() / 3);
    return d;
}

void expectSame(const Image& a, const Image& b, const char* what) {
    Difference d = compare(a, b);
    EXPECT_LE(d.fraction, 0.001) << what << ": " << d.fraction * 100 << "% of pixels differ, worst " << d.worst;
}

Image headless(const std::string& preset, int w, int h, const std::vector<std::string>& sets = {}) {
    static int n = 0;
    std::string out = scratchDir("window_headless") + "/h" + std::to_string(n++) + ".png";
    std::vector<std::string> args = {"--headless", "--preset", preset, "--out", out,
                                     "--width", std::to_string(w), "--height", std::to_string(h)};
    for (const auto& s : sets) {
        args.push_back("--set");
        args.push_back(s);
    }
    RunResult r = runPlayground(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return loadPng(out);
}

std::string presetFile(const std::string& name, const std::string& text) {
    return writeFile(scratchDir("window_presets"), name, text);
}

const char* kCoarseSphere = "title = \"Coarse sphere\"\n[mesh]\nsource = \"sphere\"\nresolution = 10\n";

TEST(Window, ThreeDFrameMatchesTheHeadlessRender) {
    std::string shot = scratchDir("window") + "/default_3d.png";
    fs::remove(shot);
    std::string preset = sourceDir() + "/presets/default.toml";
    PlaygroundWindow w({"--preset", preset, "--screenshot", shot, "--hide-ui"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    Image photo = w.photograph();  // the real window, with ImageMagick's import
    ASSERT_EQ(w.close(), 0) << w.readLog();
    Image frame = loadPng(shot);
    ASSERT_FALSE(frame.empty());
    Image reference = headless(preset, frame.width, frame.height);
    expectSame(frame, reference, "--screenshot against headless");
    ASSERT_EQ(photo.width, frame.width);
    expectSame(photo, reference, "import -window against headless");
}

TEST(Window, ShadingKeysSwitchTheModel) {
    std::string preset = presetFile("coarse.toml", kCoarseSphere);
    PlaygroundWindow w({"--preset", preset, "--hide-ui"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    Image phong = w.photograph();
    Image expected[3];
    const char* models[] = {"flat", "gouraud", "phong"};
    for (int i = 0; i < 3; ++i)
        expected[i] = headless(preset, phong.width, phong.height, {std::string("shading.model=") + models[i]});
    expectSame(phong, expected[2], "at start (Phong)");
    for (int i : {0, 1, 2}) {
        w.key(std::to_string(i + 1));
        settle();
        Image now = w.photograph();
        expectSame(now, expected[i], models[i]);
        // ... and it is not one of the other models.
        for (int j = 0; j < 3; ++j)
            if (j != i) {
                EXPECT_GT(compare(now, expected[j]).fraction, 0.01) << models[i] << " looks like " << models[j];
            }
    }
    EXPECT_EQ(w.close(), 0);
}

TEST(Window, OtherKeysToggleFogToonAndWireframe) {
    std::string preset = presetFile("keys.toml", kCoarseSphere);
    PlaygroundWindow w({"--preset", preset, "--hide-ui"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    Image start = w.photograph();
    struct Case {
        const char* key;
        std::string set;
    } cases[] = {{"f", "fog.enabled=true"}, {"t", "shading.toon_levels=4"}, {"w", "shading.wireframe=true"}};
    for (const Case& c : cases) {
        w.key(c.key);
        settle();
        expectSame(w.photograph(), headless(preset, start.width, start.height, {c.set}), c.key);
        w.key(c.key);  // and back
        settle();
        expectSame(w.photograph(), start, (std::string(c.key) + " twice").c_str());
    }
    EXPECT_EQ(w.close(), 0);
}

TEST(Window, PresetSavedFromTheUiReloadsToTheSameImage) {
    std::string preset = presetFile("to_save.toml", kCoarseSphere);
    std::string shot = scratchDir("window") + "/saved_3d.png";
    PlaygroundWindow w({"--preset", preset, "--hide-ui", "--screenshot", shot});
    ASSERT_TRUE(w.ok()) << w.readLog();
    w.key("2");
    w.key("f");
    w.key("t");
    settle();
    w.key("ctrl+s");
    settle();
    ASSERT_EQ(w.close(), 0) << w.readLog();
    std::string saved = readText(preset);
    EXPECT_NE(saved.find("gouraud"), std::string::npos) << saved;
    Image frame = loadPng(shot);
    ASSERT_FALSE(frame.empty());
    expectSame(frame, headless(preset, frame.width, frame.height), "saved preset");
    // No temporary file is left beside it.
    for (auto& e : fs::directory_iterator(fs::path(preset).parent_path()))
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(Window, ResizingFollowsTheWindowsAspectRatio) {
    std::string preset = presetFile("resize.toml", kCoarseSphere);
    std::string shot = scratchDir("window") + "/resized_3d.png";
    PlaygroundWindow w({"--preset", preset, "--hide-ui", "--screenshot", shot});
    ASSERT_TRUE(w.ok()) << w.readLog();
    w.resize(640, 640);
    settle();
    ASSERT_EQ(w.close(), 0) << w.readLog();
    Image frame = loadPng(shot);
    ASSERT_EQ(frame.width, 640);
    ASSERT_EQ(frame.height, 640);
    // A square window shows the sphere round, as headless does at 640x640, and keeps the preset's 16:9
    // framing (framedCamera): the field of view widened to tan(fov' / 2) = tan(25 degrees) x 16/9.
    const double fov = glm::degrees(2.0 * std::atan(std::tan(glm::radians(25.0)) * 1280.0 / 720.0));
    expectSame(frame, headless(preset, 640, 640, {"camera.fov_y=" + std::to_string(fov)}), "640x640");
}

TEST(Window, MouseOrbitsAndRResetsTheCamera) {
    std::string preset = presetFile("orbit.toml", "[mesh]\nsource = \"cube\"\n[transform]\nrotate = [10, 20, 0]\n");
    PlaygroundWindow w({"--preset", preset, "--hide-ui"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    Image start = w.photograph();
    w.drag(640, 360, 150, 40);
    settle();
    Image orbited = w.photograph();
    EXPECT_GT(compare(orbited, start).fraction, 0.02) << "a left drag should orbit the camera";
    w.key("r");
    settle();
    expectSame(w.photograph(), start, "after R");
    w.drag(640, 360, 100, 0, 3);  // right drag pans
    settle();
    EXPECT_GT(compare(w.photograph(), start).fraction, 0.02) << "a right drag should pan";
    EXPECT_EQ(w.close(), 0);
}

// The Presets panel at its default place (fresh XDG_CONFIG_HOME): the list's
// first rows are the opened preset's folder, which sorts before presets/.
constexpr int kListX = 990, kFirstRowY = 127, kRowHeight = 17;
constexpr int kSaveAsFieldX = 1060, kSaveAsButtonX = 1185, kSaveRowY = 267;

TEST(Window, BrokenPresetChosenInTheUiLeavesTheSceneAsItWas) {
    std::string dir = scratchDir("window_ui_presets");
    for (auto& e : fs::directory_iterator(dir)) fs::remove(e.path());
    std::string good = writeFile(dir, "a_good.toml", "title = \"Good\"\n[mesh]\nsource = \"torus\"\n");
    writeFile(dir, "b_broken.toml", "title = \"Broken\"\n[fog]\ndensity = 3\n");
    std::string shot = scratchDir("window") + "/after_broken.png";
    PlaygroundWindow w({"--preset", good, "--screenshot", shot});
    ASSERT_TRUE(w.ok()) << w.readLog();
    w.click(kListX, kFirstRowY + kRowHeight);  // b_broken.toml
    settle();
    Image photo = w.photograph();
    ASSERT_EQ(w.close(), 0) << w.readLog();
    Image frame = loadPng(shot);
    ASSERT_FALSE(frame.empty());
    expectSame(frame, headless(good, frame.width, frame.height), "scene after choosing a broken preset");
    // The error is shown in the panel in red (the message's colour, 255,102,102).
    int red = 0;
    for (int y = kSaveRowY; y < kSaveRowY + 60; ++y)
        for (int x = 935; x < 1265; ++x) {
            glm::vec3 c = photo.at(x, y);
            red += (c.r > 0.9f && c.g < 0.5f && c.b < 0.5f) ? 1 : 0;
        }
    EXPECT_GT(red, 20) << "no error text under the preset list";
}

TEST(Window, SaveAsWritesANewPresetThatReloads) {
    std::string dir = scratchDir("window_ui_saveas");
    for (auto& e : fs::directory_iterator(dir)) fs::remove(e.path());
    std::string start = writeFile(dir, "a_start.toml", "title = \"Start\"\n[mesh]\nsource = \"cube\"\n[transform]\nrotate = [20, 30, 0]\n");
    std::string shot = scratchDir("window") + "/saveas_3d.png";
    PlaygroundWindow w({"--preset", start, "--screenshot", shot});
    ASSERT_TRUE(w.ok()) << w.readLog();
    w.click(kSaveAsFieldX, kSaveRowY);
    std::system("timeout 10 xdotool type --delay 30 copy_of_start");
    w.click(kSaveAsButtonX, kSaveRowY);
    settle();
    ASSERT_EQ(w.close(), 0) << w.readLog();
    std::string copy = dir + "/copy_of_start.toml";
    ASSERT_TRUE(fs::exists(copy)) << w.readLog();
    Image frame = loadPng(shot);
    expectSame(frame, headless(copy, frame.width, frame.height), "Save as");
}

// Two quads in the middle of the view, away from the panels: a click on one
// outlines it (orange edges), a click on the background hides the outline.
TEST(Window, AClickSelectsTheObjectUnderTheCursorAndOutlinesIt) {
    const std::string preset = presetFile("pick.toml", R"(
[camera]
projection = "orthographic"
ortho_height = 6
[background]
color = [0, 0, 0]
[[objects]]
name = "left"
[objects.mesh]
source = "quad"
[objects.transform]
translate = [-1.3, 0, 0]
scale = [0.8, 0.8, 1]
[objects.material]
color = [0.1, 0.1, 0.9]
specular = 0
[[objects]]
name = "right"
[objects.mesh]
source = "quad"
[objects.transform]
translate = [1.3, 0, 0]
scale = [0.8, 0.8, 1]
[objects.material]
color = [0.1, 0.1, 0.9]
specular = 0
)");
    PlaygroundWindow w({"--preset", preset});
    ASSERT_TRUE(w.ok()) << w.readLog();
    settle();
    // Orange: the outline colour (1, 0.55, 0.1); the quads are blue, the background black.
    auto orangeIn = [](const Image& img, int x0, int x1) {
        int n = 0;
        for (int y = 200; y < 520; ++y)
            for (int x = x0; x < x1; ++x) {
                glm::vec3 c = img.at(x, y);
                n += c.r > 0.8f && c.g > 0.35f && c.g < 0.75f && c.b < 0.3f;
            }
        return n;
    };
    Image before = w.photograph();
    EXPECT_EQ(orangeIn(before, 400, 880), 0);
    // The right quad: x = 1.3 of 6 * 16/9 world units across 1280 pixels, at 640 + 1.3 * 120 = 796.
    w.click(796, 360);
    settle();
    Image picked = w.photograph();
    EXPECT_GT(orangeIn(picked, 640, 880), 200) << "the right quad is outlined";
    EXPECT_EQ(orangeIn(picked, 400, 640), 0) << "the left one is not";
    w.click(484, 360);  // the left quad
    settle();
    Image other = w.photograph();
    EXPECT_GT(orangeIn(other, 400, 640), 200);
    EXPECT_EQ(orangeIn(other, 640, 880), 0);
    w.click(640, 600);  // the background
    settle();
    EXPECT_EQ(orangeIn(w.photograph(), 400, 880), 0);
    EXPECT_EQ(w.close(), 0) << w.readLog();
}

// I, then a click on the view, pins the pixel inspector there: its panel shows the fragment's numbers,
// the log says the pixel, what was hit and the evaluated colour beside the frame's, and a click while
// armed does not select (no outline).
TEST(Window, TheInspectorPinsAProbeWhereClicked) {
    const std::string preset = presetFile("inspect.toml", R"(
[mesh]
source = "sphere"
resolution = 64
[[lights]]
position = [2, 2, 3]
color = [1.0, 0.9, 0.8]
)");
    PlaygroundWindow w({"--preset", preset});
    ASSERT_TRUE(w.ok()) << w.readLog();
    settle();
    const Image before = w.photograph();
    w.key("i");
    settle(0.3);
    w.click(700, 330);  // on the sphere, up and right of its centre
    settle(1.0);
    const std::string log = w.readLog();
    const size_t at = log.find("inspector: pixel 700,330: objects.0, final ");
    ASSERT_NE(at, std::string::npos) << log;
    int f[3] = {0, 0, 0}, b[3] = {0, 0, 0};
    ASSERT_EQ(std::sscanf(log.c_str() + at, "inspector: pixel 700,330: objects.0, final %d,%d,%d, framebuffer %d,%d,%d",
                          &f[0], &f[1], &f[2], &b[0], &b[1], &b[2]),
              6)
        << log;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(f[c], b[c], 1) << c;
    // The frame's pixel is the one the photograph shows there (before the panel covered anything).
    const glm::vec3 seen = before.at(700, 330);
    EXPECT_NEAR(b[0], seen.r * 255.0f, 2.0f);
    // The panel opened: the photograph differs where it sits (bottom, right of the scene controls).
    const Image after = w.photograph();
    int changed = 0;
    for (int y = 600; y < 700; ++y)
        for (int x = 450; x < 900; ++x) changed += glm::length(after.at(x, y) - before.at(x, y)) > 0.1f;
    EXPECT_GT(changed, 1000);
    EXPECT_EQ(w.close(), 0);
}

// [compare]: the window shows the scene twice, split at the preset's divider, the right-hand side with
// the keys changed (here the colour), labels on both; C hides the split; a drag moves the divider.
TEST(Window, CompareSplitsTheViewAndCTogglesIt) {
    const std::string preset = presetFile("compare.toml", R"(
[mesh]
source = "quad"
[transform]
scale = [3, 3, 1]
[material]
color = [0.9, 0.1, 0.1]
specular = 0
ambient = 1
diffuse = 0
[compare]
right = { "material.color" = [0.1, 0.1, 0.9] }
divider = 0.5
)");
    PlaygroundWindow w({"--preset", preset, "--hide-ui"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    settle();
    const Image split = w.photograph();
    auto red = [](glm::vec3 c) { return c.r > 0.6f && c.b < 0.3f; };
    auto blue = [](glm::vec3 c) { return c.b > 0.6f && c.r < 0.3f; };
    EXPECT_TRUE(red(split.at(560, 400))) << "left of the divider: the preset";
    EXPECT_TRUE(blue(split.at(720, 400))) << "right of it: the changed colour";
    EXPECT_GT(split.at(640, 400).g, 0.85f) << "the divider";
    // The divider, dragged to three quarters: the right-hand colour starts there.
    w.drag(640, 400, 320, 0);
    settle();
    const Image moved = w.photograph();
    EXPECT_TRUE(red(moved.at(900, 400)));
    EXPECT_TRUE(blue(moved.at(1000, 400)));
    w.key("c");
    settle();
    const Image single = w.photograph();
    EXPECT_TRUE(red(single.at(1000, 400))) << "C: the split is gone";
    EXPECT_EQ(w.close(), 0);
}

// PgDn / PgUp walk presets/lessons.txt: from default.toml (the first lesson) to the second and back.
TEST(Window, PageDownAndUpWalkTheLessons) {
    PlaygroundWindow w({"--preset", sourceDir() + "/presets/default.toml"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    settle();
    w.key("Next");
    settle();
    EXPECT_NE(w.readLog().find("lesson 2 of "), std::string::npos) << w.readLog();
    EXPECT_NE(w.readLog().find("presets/wireframe.toml"), std::string::npos) << w.readLog();
    w.key("Prior");
    settle();
    EXPECT_NE(w.readLog().find("lesson 1 of "), std::string::npos) << w.readLog();
    EXPECT_EQ(w.close(), 0);
}

}  // namespace
}  // namespace sp::test

namespace sp::test {
namespace {

// V, then a click near the apex of a triangle: the apex (the nearest vertex) traced through the chain.
// Orthographic, 3 units high in 720 pixels (240 px a unit), the triangle moved 0.5 right: the apex
// (0, 1, 0) is at world (0.5, 1, 0), NDC (0.5 / (1.5 x 16/9), 1 / 1.5) and window (640 + 0.5 x 240, 360 + 240) = (760, 600) from the bottom.
TEST(Window, VThenAClickTracesTheNearestVertex) {
    const std::string preset = presetFile("vertex.toml", R"(
[camera]
projection = "orthographic"
ortho_height = 3
position = [0, 0, 3]
target = [0, 0, 0]
[mesh]
source = "triangle"
[transform]
translate = [0.5, 0, 0]
)");
    PlaygroundWindow w({"--preset", preset});
    ASSERT_TRUE(w.ok()) << w.readLog();
    w.key("v");
    settle(0.3);
    w.click(752, 150);  // inside, near the apex (at 760, 120 from the top)
    settle();
    const std::string log = w.readLog();
    EXPECT_NE(log.find("vertex: objects.0 vertex 2: local (0, 1, 0), world (0.5, 1, 0), eye (0.5, 1, -3, 1)"),
              std::string::npos) << log;
    EXPECT_NE(log.find("ndc (0.188, 0.667,"), std::string::npos) << log;
    EXPECT_NE(log.find("window (760, 600,"), std::string::npos) << log;
    // The marker (cyan) beside the apex.
    Image photo = w.photograph();
    int cyan = 0;
    for (int y = 110; y < 130; ++y)
        for (int x = 750; x < 770; ++x) {
            glm::vec3 c = photo.at(x, y);
            cyan += (c.b > 0.8f && c.g > 0.7f && c.r < 0.5f) ? 1 : 0;
        }
    EXPECT_GT(cyan, 8) << "no vertex marker at the apex";
    EXPECT_EQ(w.close(), 0);
}

}  // namespace
}  // namespace sp::test

namespace sp::test {
namespace {

// G and O: the world axes and the observer inset appear and go (the scene's [debug] keys).
TEST(Window, GAndOToggleTheGizmosAndTheObserver) {
    const std::string preset = presetFile("gizmo_keys.toml", R"(
[background]
color = [0, 0, 0]
[camera]
projection = "orthographic"
ortho_height = 6
position = [0, 0, 5]
target = [0, 0, 0]
[[objects]]
visible = false
)");
    PlaygroundWindow w({"--preset", preset, "--hide-ui"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    auto redAt = [](const Image& im, int x, int y) {
        for (int dy = -1; dy <= 1; ++dy) {
            glm::vec3 c = im.at(x, y + dy);
            if (c.r > 0.6f && c.g < 0.4f && c.b < 0.4f) return true;
        }
        return false;
    };
    // 720 pixels for 6 units: the x axis runs from (640, 360) to (880, 360).
    EXPECT_FALSE(redAt(w.photograph(), 760, 360));
    w.key("g");
    settle();
    Image axes = w.photograph();
    EXPECT_TRUE(redAt(axes, 760, 360)) << "no x axis after G";
    w.key("o");
    settle();
    Image observer = w.photograph();
    // The inset: two fifths at the bottom right, 8 pixels in (512 x 288 at x 760, rows 424..711), framed in
    // light grey.
    glm::vec3 frame = observer.at(759, 600);
    EXPECT_NEAR(frame.r, 0.85f, 0.03f) << "no observer frame after O";
    w.key("o");
    w.key("g");
    settle();
    Image off = w.photograph();
    EXPECT_FALSE(redAt(off, 760, 360));
    EXPECT_LT(off.at(759, 600).r, 0.1f);
    EXPECT_EQ(w.close(), 0);  // the gizmos were toggled: the prompt asks, and the driver discards
}

}  // namespace
}  // namespace sp::test

namespace sp::test {
namespace {

// [animation] in the window: it plays; Space freezes it; `.` steps one frame forward and `,` one back.
TEST(Window, SpacePausesTheAnimationAndCommaPeriodStepFrames) {
    const std::string preset = presetFile("turntable_keys.toml", R"(
[mesh]
source = "cube"
[camera]
position = [0, 1.5, 4]
[animation]
duration = 4
fps = 8
camera = "turntable"
)");
    PlaygroundWindow w({"--preset", preset, "--hide-ui"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    const Image a = w.photograph();
    settle(0.5);
    EXPECT_NE(w.photograph().rgb, a.rgb) << "the turntable does not turn";
    w.key("space");
    settle();
    const Image paused = w.photograph();
    settle(0.5);
    EXPECT_EQ(w.photograph().rgb, paused.rgb) << "Space did not pause";
    w.key("period");
    settle();
    const Image next = w.photograph();
    EXPECT_NE(next.rgb, paused.rgb) << "'.' did not step";
    w.key("period");
    settle();
    EXPECT_NE(w.photograph().rgb, next.rgb) << "a second '.' did not step";
    w.key("comma");
    settle();
    EXPECT_EQ(w.photograph().rgb, next.rgb) << "',' did not step back to the frame before";
    EXPECT_EQ(w.close(), 0);
}

}  // namespace
}  // namespace sp::test

namespace sp::test {
namespace {

// The last "inspector: pixel X,Y: ..., p (x, y, z)" line of the log: the pixel and the surface point.
bool lastProbe(const std::string& log, int& x, int& y, glm::vec3& p) {
    const size_t at = log.rfind("inspector: pixel ");
    if (at == std::string::npos) return false;
    const size_t pp = log.find(", p (", at);
    return pp != std::string::npos && std::sscanf(log.c_str() + at, "inspector: pixel %d,%d", &x, &y) == 2 &&
           std::sscanf(log.c_str() + pp, ", p (%f, %f, %f)", &p.x, &p.y, &p.z) == 3;
}

// Issue #24: docking moves the view; a pinned probe stays on its surface point (it used to probe the same
// window pixel again, another point of the sphere), and so does undocking.
TEST(Window, APinnedProbeFollowsItsSurfacePointWhenThePanelsDock) {
    std::string preset = presetFile("pin_dock.toml", "[mesh]\nsource = \"sphere\"\nresolution = 64\n");
    PlaygroundWindow w({"--preset", preset});
    ASSERT_TRUE(w.ok()) << w.readLog();
    settle();
    w.key("i");
    settle(0.3);
    w.click(700, 330);
    settle(1.0);
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0, x2 = 0, y2 = 0;
    glm::vec3 p0, p1, p2;
    ASSERT_TRUE(lastProbe(w.readLog(), x0, y0, p0)) << w.readLog();
    w.key("d");
    settle(1.0);
    ASSERT_TRUE(lastProbe(w.readLog(), x1, y1, p1)) << w.readLog();
    EXPECT_NE(x1, x0) << "the view moved right of the panels: the point is elsewhere on the screen";
    // A pixel of a unit sphere about 300 pixels across is under 0.01 world units.
    EXPECT_LT(glm::length(p1 - p0), 0.02f) << "docked, the probe is on another surface point";
    w.key("d");
    settle(1.0);
    ASSERT_TRUE(lastProbe(w.readLog(), x2, y2, p2)) << w.readLog();
    EXPECT_LT(glm::length(p2 - p0), 0.02f) << "undocked, the probe is on another surface point";
    EXPECT_EQ(w.close(), 0);
}

}  // namespace
}  // namespace sp::test
