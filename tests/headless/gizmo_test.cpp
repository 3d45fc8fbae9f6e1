// The gizmos in the picture: the world axes and the light lines where the camera puts them, and the
// observer inset with its frame, the scene and the frustum, which the pixel inspector names as such.
#include <gtest/gtest.h>

#include "test_support.h"

namespace sp::test {
namespace {

// 800 x 600, orthographic 6 units high: 100 pixels a unit, the origin at pixel (400, 300) from the top.
const char* kStage = R"(
[output]
width = 800
height = 600
[background]
color = [0, 0, 0]
[camera]
projection = "orthographic"
ortho_height = 6
position = [0, 0, 5]
target = [0, 0, 0]
[[objects]]
visible = false
[[lights]]
position = [2, 2, 0]
color = [0, 0, 1]
)";

bool red(const glm::vec3& c) { return c.r > 0.6f && c.g < 0.4f && c.b < 0.4f; }
bool green(const glm::vec3& c) { return c.g > 0.6f && c.r < 0.4f && c.b < 0.4f; }
bool blue(const glm::vec3& c) { return c.b > 0.6f && c.r < 0.2f && c.g < 0.2f; }
bool dark(const glm::vec3& c) { return c.r < 0.05f && c.g < 0.05f && c.b < 0.05f; }

// Whether any pixel within `r` rows of (x, y) passes.
template <class F>
bool near(const Image& im, int x, int y, int r, F f) {
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx)
            if (f(im.at(x + dx, y + dy))) return true;
    return false;
}

TEST(Gizmos, TheAxesRunTwoUnitsFromTheOrigin) {
    Image im = render("gizmo_axes", std::string(kStage) + "[debug]\naxes = true\n");
    ASSERT_EQ(im.width, 800);
    EXPECT_TRUE(near(im, 500, 300, 1, red)) << "x axis at (1, 0, 0)";
    EXPECT_TRUE(near(im, 590, 300, 1, red)) << "x axis at (1.9, 0, 0)";
    EXPECT_FALSE(near(im, 620, 300, 2, red)) << "x axis past its 2 units";
    EXPECT_TRUE(near(im, 400, 200, 1, green)) << "y axis at (0, 1, 0)";
    EXPECT_FALSE(near(im, 400, 80, 2, green)) << "y axis past its 2 units";
    EXPECT_TRUE(dark(im.at(300, 400))) << "the background elsewhere";
}

TEST(Gizmos, ALightLineRunsFromTheLightToTheObject) {
    Image im = render("gizmo_light_line", std::string(kStage) + "[debug]\nlight_lines = true\n");
    // From (2, 2, 0) to the origin: through (1, 1, 0) = pixel (500, 200), in the light's blue.
    EXPECT_TRUE(near(im, 500, 200, 1, blue));
    EXPECT_TRUE(near(im, 550, 150, 1, blue));
    EXPECT_FALSE(near(im, 500, 300, 3, blue));
    Image off = render("gizmo_off", kStage);
    EXPECT_FALSE(near(off, 500, 200, 2, blue)) << "a line with the gizmos off";
}

TEST(Gizmos, TheObserverInsetShowsTheSceneAndTheFrustumAndTheInspectorSaysSo) {
    const std::string preset = std::string(kStage) + "[debug]\nobserver = true\n";
    std::string visible = preset;
    visible.replace(visible.find("visible = false"), 15, "visible = true");
    visible.replace(visible.find("color = [0, 0, 1]"), 17, "color = [1, 1, 1]");
    const std::string dir = scratchDir("gizmos");
    const std::string path = writeFile(dir, "observer.toml", visible);
    const std::string png = dir + "/observer.png";
    RunResult r = runPlayground({"--headless", "--preset", path, "--out", png, "--probe", "600,500", "--probe", "100,100"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    Image im = loadPng(png);
    // The inset: 320 x 240 at GL (472, 8), so rows 352..591 and columns 472..791 of the PNG; a light frame
    // 2 pixels wide around it.
    glm::vec3 frame = im.at(470, 500);
    EXPECT_NEAR(frame.r, 0.85f, 0.02f) << "no frame left of the inset";
    glm::vec3 below = im.at(600, 593);
    EXPECT_NEAR(below.g, 0.85f, 0.02f) << "no frame under the inset";
    // Inside: the sphere (its orange) and the frustum's yellow near plane or white edges.
    int orange = 0, lines = 0;
    for (int y = 352; y < 592; ++y)
        for (int x = 472; x < 792; ++x) {
            const glm::vec3 c = im.at(x, y);
            // The lit sphere (0.8, 0.5, 0.3), not the orange (1, 0.55, 0.1) or yellow (1, 0.9, 0.2) lines.
            orange += (c.r > 0.2f && c.r < 0.9f && c.g < 0.8f * c.r && c.b < 0.6f * c.r) ? 1 : 0;
            lines += (c.r > 0.8f && c.g > 0.5f) ? 1 : 0;
        }
    EXPECT_GT(orange, 20) << "no sphere in the observer's view";
    EXPECT_GT(lines, 50) << "no frustum in the observer's view";
    // The inspector: the inset is the observer's, not a fragment; elsewhere the scene's.
    EXPECT_NE(r.out.find("\"hit\": \"observer\""), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"hit\": \"background\""), std::string::npos) << r.out;
}

}  // namespace
}  // namespace sp::test
