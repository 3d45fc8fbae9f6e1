// A large model loads off the frame loop: while it loads the previous scene
// keeps drawing and answering keys, a progress bar moves, frames stay short;
// Esc abandons the load and keeps the old mesh.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "window_driver.h"

namespace sp::test {
namespace {

namespace fs = std::filesystem;

// A UV sphere of 2 n^2 triangles with positions, UVs and normals (n = 1000: 2M triangles, about 210 MB).
std::string bigSphere(const std::string& dir, int n) {
    const std::string path = dir + "/big_" + std::to_string(n) + ".obj";
    if (fs::exists(path)) return path;
    std::ofstream out(path + ".tmp", std::ios::binary);
    std::string buf;
    char line[160];
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const double u = double(i) / n, v = double(j) / n, phi = 3.14159265358979 * v, th = 6.28318530717959 * u;
            const double x = std::sin(phi) * std::cos(th), y = -std::cos(phi), z = std::sin(phi) * std::sin(th);
            buf.append(line, size_t(std::snprintf(line, sizeof line, "v %.5f %.5f %.5f\nvt %.5f %.5f\nvn %.5f %.5f %.5f\n",
                                                  x, y, z, u, v, x, y, z)));
            if (buf.size() > (1 << 20)) out << buf, buf.clear();
        }
    const int w = n + 1;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const int a = j * w + i + 1, b = a + 1, c = a + w + 1, d = a + w;
            buf.append(line, size_t(std::snprintf(line, sizeof line, "f %d/%d/%d %d/%d/%d %d/%d/%d\nf %d/%d/%d %d/%d/%d %d/%d/%d\n",
                                                  a, a, a, c, c, c, b, b, b, a, a, a, d, d, d, c, c, c)));
            if (buf.size() > (1 << 20)) out << buf, buf.clear();
        }
    out << buf;
    out.close();
    fs::rename(path + ".tmp", path);
    return path;
}

// The progress bar's fill (ImGui's PlotHistogram colour, about (230, 179, 0)) in the bottom fifth of the window.
bool showsProgressBar(const Image& img) {
    int n = 0;
    for (int y = img.height * 4 / 5; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const glm::vec3 c = img.at(x, y);
            n += c.r > 0.8f && c.g > 0.6f && c.g < 0.8f && c.b < 0.1f;
        }
    return n > 50;
}

int differing(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height) return -1;
    int n = 0;
    for (size_t i = 0; i < a.rgb.size(); i += 3)
        n += std::abs(int(a.rgb[i]) - int(b.rgb[i])) + std::abs(int(a.rgb[i + 1]) - int(b.rgb[i + 1])) +
                 std::abs(int(a.rgb[i + 2]) - int(b.rgb[i + 2])) > 12;
    return n;
}

struct Scene {
    std::string dir, preset, big;
};

Scene scene() {
    Scene s;
    s.dir = scratchDir("window_model_loading");
    s.big = bigSphere(scratchDir("window_model_data"), 1000);
    s.preset = writeFile(s.dir, "scene.toml", "[mesh]\nsource = \"sphere\"\nresolution = 10\n[output]\nwidth = 480\nheight = 360\n");
    return s;
}

// Switches the preset to the big model (live reload) and photographs it every 250 ms until the window
// says the load ended (finished or cancelled); returns the photographs that show the bar. `key` is
// pressed once, after the first of them.
std::vector<Image> photographTheLoad(PlaygroundWindow& w, const Scene& s, double limit_s, const std::string& key = "") {
    writeFile(s.dir, "scene.toml", "[mesh]\nsource = \"" + s.big + "\"\n[output]\nwidth = 480\nheight = 360\n");
    std::vector<Image> shots;
    const auto start = std::chrono::steady_clock::now();
    bool pressed = false;
    while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < limit_s) {
        Image img = w.photograph();
        if (showsProgressBar(img)) {
            shots.push_back(img);
            if (!key.empty() && !pressed) {
                w.key(key);
                pressed = true;
            }
        }
        const std::string log = w.readLog();
        if (log.find("load finished") != std::string::npos || log.find("loading cancelled") != std::string::npos) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    return shots;
}

TEST(ModelLoading, ThePreviousSceneKeepsDrawingAndAnsweringWhileABarShowsTheLoad) {
    Scene s = scene();
    PlaygroundWindow w({"--preset", s.preset, "--hide-ui"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    settle();
    const Image before = w.photograph();
    // "w" (wireframe) pressed during the load acts on the coarse sphere at once.
    std::vector<Image> during = photographTheLoad(w, s, 120.0, "w");
    ASSERT_GE(during.size(), 2u) << "the load was too quick to photograph twice\n" << w.readLog();
    // The bar moves (or its seconds count): two photographs of the load differ.
    EXPECT_GT(differing(during.front(), during.back()), 0);
    // Above the bar, the scene: the coarse sphere, drawn in wireframe after the key.
    Image last = during.back();
    int changed_above = 0;
    for (int y = 0; y < last.height * 3 / 4; ++y)
        for (int x = 0; x < last.width; ++x)
            changed_above += glm::length(last.at(x, y) - before.at(x, y)) > 0.1f;
    EXPECT_GT(changed_above, 100) << "the wireframe key did not act during the load";
    settle(1.0);
    const std::string log = w.readLog();
    // The window says how long its frames were while it loaded.
    const size_t at = log.find("load finished: ");
    ASSERT_NE(at, std::string::npos) << log;
    double median = 0, worst = 0;
    size_t frames = 0;
    ASSERT_EQ(std::sscanf(log.c_str() + at, "load finished: %zu frames drawn during it, median %lf ms, max %lf ms", &frames,
                          &median, &worst),
              3)
        << log;
    EXPECT_GE(frames, 5u);
#if !defined(__SANITIZE_ADDRESS__)
    EXPECT_LE(median, 50.0) << log;
#endif
    EXPECT_EQ(w.close(), 0) << w.readLog();
}

TEST(ModelLoading, EscapeAbandonsTheLoadAndKeepsTheOldMesh) {
    Scene s = scene();
    PlaygroundWindow w({"--preset", s.preset, "--hide-ui"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    settle();
    const Image before = w.photograph();
    std::vector<Image> during = photographTheLoad(w, s, 120.0, "Escape");
    ASSERT_FALSE(during.empty()) << w.readLog();
    settle(1.5);
    const Image after = w.photograph();
    EXPECT_FALSE(showsProgressBar(after));
    // Still the coarse sphere, and the window still open.
    EXPECT_LT(differing(before, after), 20);
    EXPECT_NE(w.readLog().find("loading cancelled: " + s.big), std::string::npos) << w.readLog();
    EXPECT_EQ(w.close(), 0) << w.readLog();
}

}  // namespace
}  // namespace sp::test
