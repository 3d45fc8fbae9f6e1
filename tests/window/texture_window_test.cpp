// Textures in the real window: what it shows against headless renders, the
// stand-in for a missing texture, and a texture file edited while it runs.
#include <chrono>
#include <filesystem>

#include <gtest/gtest.h>

#include "window_driver.h"

namespace sp::test {
namespace {

namespace fs = std::filesystem;

int pixelsOff(const Image& a, const Image& b, int tolerance = 2) {
    if (a.width != b.width || a.height != b.height || a.empty()) return a.width * a.height + 1;
    int off = 0;
    for (size_t i = 0; i < a.rgb.size(); i += 3) {
        int m = 0;
        for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(a.rgb[i + c]) - int(b.rgb[i + c])));
        off += m > tolerance;
    }
    return off;
}

Image headlessOf(const std::string& preset, int w, int h) {
    static int n = 0;
    std::string out = scratchDir("texture_window") + "/headless" + std::to_string(n++) + ".png";
    RunResult r = runPlayground({"--headless", "--preset", preset, "--out", out, "--width", std::to_string(w), "--height",
                                 std::to_string(h)});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return loadPng(out);
}

// Normal map, height map and parallax; the skybox's cube map; environment reflection.
// Window (GLX) and headless (EGL) differ by rounding only, but the parallax
// march is discontinuous at the bricks' side faces, where a last-bit
// difference picks the neighbouring layer: measured 0.37% of pixels there,
// all on those edges. Elsewhere the bound is the window tests' 0.1%.
struct TexturedCase {
    const char* preset;
    double max_fraction;
};
class TexturedPresetInTheWindow : public ::testing::TestWithParam<TexturedCase> {};

TEST_P(TexturedPresetInTheWindow, MatchesTheHeadlessRender) {
    const TexturedCase c = GetParam();
    const std::string preset = sourceDir() + "/presets/" + c.preset + ".toml";
    std::string shot = scratchDir("texture_window") + "/" + c.preset + ".png";
    fs::remove(shot);
    // With the panels drawn too: ImGui's backend must not inherit the scene's sampler state, nor the scene ImGui's.
    PlaygroundWindow w({"--preset", preset, "--screenshot", shot, "--frames", "20"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    ASSERT_EQ(w.close(), 0) << w.readLog();
    Image frame = loadPng(shot);
    ASSERT_FALSE(frame.empty());
    Image reference = headlessOf(preset, frame.width, frame.height);
    EXPECT_LE(pixelsOff(frame, reference), int(c.max_fraction * frame.width * frame.height)) << c.preset;
}

INSTANTIATE_TEST_SUITE_P(Window, TexturedPresetInTheWindow,
                         ::testing::Values(TexturedCase{"parallax_occlusion", 0.01}, TexturedCase{"bricks_normal_mapped", 0.001},
                                           TexturedCase{"skybox", 0.001}, TexturedCase{"environment_reflect", 0.001},
                                           TexturedCase{"tex_mip_levels", 0.001}),
                         [](const auto& info) { return std::string(info.param.preset); });

TEST(WindowTextures, MissingTextureShowsTheCheckerAndTheError) {
    std::string dir = scratchDir("texture_window/missing");
    fs::remove(dir + "/not_there.png");
    std::string preset = writeFile(dir, "missing_texture.toml",
                                   "[mesh]\nsource = \"quad\"\n[camera]\nposition = [0, 0, 1.2]\n"
                                   "[material]\ncolor = [1, 1, 1]\nambient = 1\ndiffuse = 0\nspecular = 0\n"
                                   "[texture]\ndiffuse = \"not_there.png\"\nmag_filter = \"nearest\"\n");
    PlaygroundWindow w({"--preset", preset});
    ASSERT_TRUE(w.ok()) << w.readLog();
    settle();
    Image photo = w.photograph();
    EXPECT_NE(w.readLog().find("not_there.png"), std::string::npos) << w.readLog();
    // Creating the file loads it: the window watches where the preset says it is.
    std::vector<uint8_t> green;
    for (int i = 0; i < 4; ++i) green.insert(green.end(), {20, 180, 60});
    fs::rename(writeImage(dir, "not_there.tmp.png", 2, 2, green), dir + "/not_there.png");
    bool loaded = false;
    for (auto start = std::chrono::steady_clock::now();
         !loaded && std::chrono::steady_clock::now() - start < std::chrono::seconds(3);) {
        Image now = w.photograph();
        glm::vec3 c = now.at(now.width / 2, now.height / 2);
        loaded = std::abs(c.g - 180.0f / 255.0f) < 3.0f / 255.0f && std::abs(c.r - 20.0f / 255.0f) < 3.0f / 255.0f;
    }
    EXPECT_TRUE(loaded) << "creating the missing texture should show it\n" << w.readLog();
    ASSERT_EQ(w.close(), 0) << "a missing texture must not end the program: " << w.readLog();
    int magenta = 0, red_text = 0;
    for (int y = 0; y < photo.height; ++y)
        for (int x = 0; x < photo.width; ++x) {
            glm::vec3 c = photo.at(x, y);
            magenta += c.r > 0.95f && c.g < 0.05f && c.b > 0.95f;
            if (x > 930) red_text += c.r > 0.9f && c.g < 0.5f && c.b < 0.5f;  // the Problems panel, in red
        }
    EXPECT_GT(magenta, 10000) << "the magenta-black checker stands in for the texture";
    EXPECT_GT(red_text, 20) << "the error is listed under Problems";
}

TEST(WindowTextures, SavingTheTextureFileShowsTheNewImage) {
    std::string dir = scratchDir("texture_window/live");
    for (auto& e : fs::directory_iterator(dir)) fs::remove_all(e.path());
    auto solid = [&](const std::string& name, uint8_t r, uint8_t g, uint8_t b) {
        std::vector<uint8_t> rgb;
        for (int i = 0; i < 16; ++i) rgb.insert(rgb.end(), {r, g, b});
        return writeImage(dir, name, 4, 4, rgb);
    };
    std::string tex = solid("paint.png", 200, 40, 40);
    std::string preset = writeFile(dir, "live.toml",
                                   "[mesh]\nsource = \"quad\"\n[camera]\nposition = [0, 0, 1.2]\n"
                                   "[material]\ncolor = [1, 1, 1]\nambient = 1\ndiffuse = 0\nspecular = 0\n"
                                   "[texture]\ndiffuse = \"paint.png\"\n");
    PlaygroundWindow w({"--preset", preset, "--hide-ui"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    settle();
    Image before = w.photograph();
    EXPECT_NEAR(before.at(before.width / 2, before.height / 2).r, 200.0f / 255.0f, 2.0f / 255.0f);
    // An image editor's save: write a new file beside it, rename it over.
    std::string next = solid("paint.tmp.png", 30, 60, 220);
    fs::rename(next, tex);
    bool shown = false;
    auto start = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - start < std::chrono::seconds(3)) {
        Image now = w.photograph();
        glm::vec3 c = now.at(now.width / 2, now.height / 2);
        if (std::abs(c.b - 220.0f / 255.0f) < 2.5f / 255.0f && std::abs(c.r - 30.0f / 255.0f) < 2.5f / 255.0f) {
            shown = true;
            break;
        }
    }
    EXPECT_TRUE(shown) << "the new texture did not show within 3 s\n" << w.readLog();
    EXPECT_EQ(w.close(), 0);
}

}  // namespace
}  // namespace sp::test
