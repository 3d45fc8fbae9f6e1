// Rendered pixels against the course's formulas, computed on the CPU.
#include <set>

#include <gtest/gtest.h>

#include "reference_shading.h"
#include "test_support.h"

namespace sp::test {
namespace {

// 8-bit output: one step of quantization, plus the difference between the
// tessellated sphere (resolution 256) and the analytic one the test casts rays at.
constexpr float kTolerance = 3.0f / 255.0f;

const char* kSpherePreset = R"(
[mesh]
source = "sphere"
resolution = 256
[output]
width = 320
height = 240
)";

float maxAbs(const glm::vec3& a) { return std::max({std::fabs(a.x), std::fabs(a.y), std::fabs(a.z)}); }

// Compares every `step`-th sphere pixel (away from the silhouette) with `expected`.
template <typename Expected>
void expectSpherePixels(const Image& img, const RefCamera& cam, Expected expected, float tolerance = kTolerance,
                        int step = 7) {
    ASSERT_FALSE(img.empty());
    int checked = 0;
    float worst = 0.0f;
    for (int y = 0; y < img.height; y += step) {
        for (int x = 0; x < img.width; x += step) {
            auto p = hitSphere(cam, x, y, glm::vec3(0.0f), 1.0f);
            if (!p) continue;
            glm::vec3 n = glm::normalize(*p);
            if (glm::dot(n, glm::normalize(cam.position - *p)) < 0.25f) continue;  // near the silhouette
            glm::vec3 want = saturate(expected(*p, n));
            glm::vec3 got = img.at(x, y);
            float err = maxAbs(got - want);
            worst = std::max(worst, err);
            EXPECT_LE(err, tolerance) << "pixel (" << x << "," << y << ") got " << got.x << "," << got.y << ","
                                      << got.z << " expected " << want.x << "," << want.y << "," << want.z;
            ++checked;
            if (::testing::Test::HasFailure() && checked > 20) return;
        }
    }
    EXPECT_GT(checked, 100);
    ::testing::Test::RecordProperty("worst_error_255", int(worst * 255.0f + 0.5f));
}

TEST(Shading, PhongSphereMatchesTheFormula) {
    Image img = render("phong_sphere", kSpherePreset);
    RefCamera cam;
    std::vector<RefLight> lights = {{{2, 2, 3}}};
    expectSpherePixels(img, cam, [&](glm::vec3 p, glm::vec3 n) { return phong(p, n, cam.position, lights, {}); });
}

TEST(Shading, MaterialAndLightParametersEnterTheFormula) {
    std::string preset = std::string(kSpherePreset) + R"(
[material]
color = [0.2, 0.6, 0.9]
ambient = 0.3
diffuse = 0.5
specular = 0.8
shininess = 12
[[lights]]
position = [-1.5, 1.0, 2.5]
color = [1.0, 0.9, 0.6]
)";
    Image img = render("material_params", preset);
    RefCamera cam;
    RefMaterial m{{0.2f, 0.6f, 0.9f}, 0.3f, 0.5f, 0.8f, 12.0f};
    std::vector<RefLight> lights = {{{-1.5f, 1.0f, 2.5f}, {1.0f, 0.9f, 0.6f}}};
    expectSpherePixels(img, cam, [&](glm::vec3 p, glm::vec3 n) { return phong(p, n, cam.position, lights, m); });
}

TEST(Shading, TwoColouredLightsLightTwoSides) {
    std::string preset = std::string(kSpherePreset) + R"(
[material]
color = [0.9, 0.9, 0.9]
[[lights]]
position = [-4.0, 0.0, 1.0]
color = [1.0, 0.0, 0.0]
[[lights]]
position = [4.0, 0.0, 1.0]
color = [0.0, 0.0, 1.0]
)";
    Image img = render("two_lights", preset);
    RefCamera cam;
    std::vector<RefLight> lights = {{{-4, 0, 1}, {1, 0, 0}}, {{4, 0, 1}, {0, 0, 1}}};
    RefMaterial m;
    m.color = glm::vec3(0.9f);
    expectSpherePixels(img, cam, [&](glm::vec3 p, glm::vec3 n) { return phong(p, n, cam.position, lights, m); });
    // The left of the sphere is red, the right blue.
    glm::vec3 left = img.at(100, 120), right = img.at(220, 120);
    EXPECT_GT(left.r, left.b + 0.2f);
    EXPECT_GT(right.b, right.r + 0.2f);
}

// debug.view ambient / diffuse / specular / light_N: each term or light alone, as the formula's
// parts, with neither toon nor fog applied to them (both are on in this preset).
TEST(Shading, TermViewsShowEachTermAndEachLightAlone) {
    const std::string preset = std::string(kSpherePreset) + R"(
[material]
color = [0.2, 0.6, 0.9]
ambient = 0.3
diffuse = 0.5
specular = 0.8
shininess = 12
[shading]
toon_levels = 3
[fog]
enabled = true
distance = 4
[[lights]]
position = [-3.0, 1.0, 2.5]
color = [1.0, 0.5, 0.2]
[[lights]]
position = [0.0, 0.0, 5.0]
color = [0.4, 0.4, 0.4]
enabled = false
[[lights]]
position = [3.0, 2.0, 2.0]
color = [0.2, 0.4, 1.0]
)";
    RefCamera cam;
    RefMaterial m{{0.2f, 0.6f, 0.9f}, 0.3f, 0.5f, 0.8f, 12.0f};
    const RefLight a{{-3.0f, 1.0f, 2.5f}, {1.0f, 0.5f, 0.2f}}, b{{3.0f, 2.0f, 2.0f}, {0.2f, 0.4f, 1.0f}};
    struct Case {
        const char* view;
        std::vector<RefLight> lights;
        RefTerms terms;
    };
    const Case cases[] = {{"ambient", {a, b}, {true, false, false}},
                          {"diffuse", {a, b}, {false, true, false}},
                          {"specular", {a, b}, {false, false, true}},
                          {"light_0", {a}, {}},
                          {"light_1", {}, {}},  // disabled: black
                          {"light_2", {b}, {}},
                          {"light_7", {}, {}}};  // no such light: black
    for (const Case& c : cases) {
        SCOPED_TRACE(c.view);
        Image img = render(std::string("term_view_") + c.view, preset, {"--set", std::string("debug.view=") + c.view});
        expectSpherePixels(img, cam,
                           [&](glm::vec3 p, glm::vec3 n) { return phong(p, n, cam.position, c.lights, m, c.terms); });
    }
}

// toon_target = diffuse: the diffuse factor is quantized, alpha_d floor((n . u_l)+ N) / N C_l C_o, so a white
// sphere without ambient or specular shows exactly N + 1 grey levels, k / N alpha_d, and toon_target = color
// on the same sphere (the lit colour quantized per channel) gives the same levels only by chance: here its
// orange splits into other hues.
TEST(Shading, ToonTargetDiffuseQuantizesTheDiffuseFactor) {
    const std::string preset = std::string(kSpherePreset) + R"(
[material]
color = [1, 1, 1]
ambient = 0
diffuse = 0.8
specular = 0
[shading]
toon_levels = 4
toon_target = "diffuse"
)";
    Image img = render("toon_diffuse", preset);
    RefCamera cam;
    std::set<int> levels;
    int off = 0, checked = 0;
    for (int y = 0; y < img.height; y += 3)
        for (int x = 0; x < img.width; x += 3) {
            if (!hitSphere(cam, x, y, glm::vec3(0.0f), 1.0f)) continue;
            const glm::vec3 c = img.at(x, y);
            const int v = int(std::lround(c.r * 255.0f));
            bool on_level = false;
            for (int k = 0; k <= 4; ++k) on_level |= std::abs(v - int(std::lround(255.0f * 0.8f * float(k) / 4.0f))) <= 1;
            off += !on_level;
            if (on_level) levels.insert(v);
            EXPECT_NEAR(c.r, c.b, 1.0f / 255.0f);  // grey: the bands do not change hue
            ++checked;
        }
    EXPECT_GT(checked, 1000);
    EXPECT_LE(off, checked / 100) << "pixels between the levels (silhouette)";
    EXPECT_GE(levels.size(), 4u);
}

TEST(Shading, DisabledLightsDoNotContribute) {
    std::string preset = std::string(kSpherePreset) + R"(
[[lights]]
position = [2.0, 2.0, 3.0]
[[lights]]
position = [-3.0, 0.0, 2.0]
color = [0.0, 1.0, 0.0]
enabled = false
)";
    Image img = render("disabled_light", preset);
    RefCamera cam;
    std::vector<RefLight> lights = {{{2, 2, 3}}};
    expectSpherePixels(img, cam, [&](glm::vec3 p, glm::vec3 n) { return phong(p, n, cam.position, lights, {}); });
}

TEST(Shading, AttenuationDarkensToBlackBeyondTheDistance) {
    // Light at (0,0,3.5): the visible sphere is 2.5 to 3.6 away from it.
    std::string partial = std::string(kSpherePreset) + R"(
[[lights]]
position = [0.0, 0.0, 3.5]
attenuation_distance = 5.0
)";
    Image img = render("attenuation_partial", partial);
    RefCamera cam;
    std::vector<RefLight> lights = {{{0, 0, 3.5f}, glm::vec3(1.0f), 5.0f}};
    expectSpherePixels(img, cam, [&](glm::vec3 p, glm::vec3 n) { return phong(p, n, cam.position, lights, {}); });

    std::string beyond = std::string(kSpherePreset) + R"(
[[lights]]
position = [0.0, 0.0, 3.5]
attenuation_distance = 2.0
)";
    Image dark = render("attenuation_beyond", beyond);
    expectSpherePixels(dark, cam, [](glm::vec3, glm::vec3) { return glm::vec3(0.0f); }, 0.0f);
}

TEST(Shading, ToonQuantizesTheLitColour) {
    std::string preset = std::string(kSpherePreset) + R"(
[shading]
toon_levels = 4
)";
    Image img = render("toon", preset);
    RefCamera cam;
    std::vector<RefLight> lights = {{{2, 2, 3}}};
    // Every channel is a multiple of 1/4 (one 8-bit step of rounding allowed).
    std::set<std::tuple<int, int, int>> levels;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            auto p = hitSphere(cam, x, y, glm::vec3(0.0f), 1.0f);
            if (!p || glm::dot(glm::normalize(*p), glm::normalize(cam.position - *p)) < 0.25f) continue;
            glm::vec3 c = img.at(x, y) * 4.0f;
            EXPECT_NEAR(c.r, std::round(c.r), 4.0f / 255.0f);
            EXPECT_NEAR(c.g, std::round(c.g), 4.0f / 255.0f);
            levels.insert({int(std::round(c.r)), int(std::round(c.g)), int(std::round(c.b))});
        }
    // The lit sphere spans several levels, far fewer than a smooth render.
    EXPECT_GE(levels.size(), 3u);
    EXPECT_LE(levels.size(), 12u);
    // Away from level boundaries, the value is floor(C N) / N of the formula.
    int exact = 0;
    for (int y = 0; y < img.height; y += 5)
        for (int x = 0; x < img.width; x += 5) {
            auto p = hitSphere(cam, x, y, glm::vec3(0.0f), 1.0f);
            if (!p || glm::dot(glm::normalize(*p), glm::normalize(cam.position - *p)) < 0.25f) continue;
            glm::vec3 c = phong(*p, glm::normalize(*p), cam.position, lights, {}) * 4.0f;
            glm::vec3 frac = c - glm::floor(c);
            if (glm::any(glm::lessThan(frac, glm::vec3(0.05f))) || glm::any(glm::greaterThan(frac, glm::vec3(0.95f))))
                continue;
            EXPECT_LE(maxAbs(img.at(x, y) - saturate(glm::floor(c) / 4.0f)), 1.5f / 255.0f) << x << "," << y;
            ++exact;
        }
    EXPECT_GT(exact, 100);
}

TEST(Shading, FogBlendsTowardsItsColourWithDistance) {
    std::string preset = std::string(kSpherePreset) + R"(
[fog]
enabled = true
color = [0.5, 0.6, 0.7]
distance = 4.0
)";
    Image img = render("fog", preset);
    RefCamera cam;
    std::vector<RefLight> lights = {{{2, 2, 3}}};
    expectSpherePixels(img, cam, [&](glm::vec3 p, glm::vec3 n) {
        return fog(saturate(phong(p, n, cam.position, lights, {})), p, cam.position, {0.5f, 0.6f, 0.7f}, 4.0f);
    });
}

TEST(Shading, FogReachesItsColourBeyondTheDistance) {
    std::string preset = std::string(kSpherePreset) + R"(
[fog]
enabled = true
color = [0.5, 0.6, 0.7]
distance = 1.5
)";
    Image img = render("fog_full", preset);
    RefCamera cam;
    expectSpherePixels(img, cam, [](glm::vec3, glm::vec3) { return glm::vec3(0.5f, 0.6f, 0.7f); }, 1.0f / 255.0f);
    // The background is not fogged.
    EXPECT_LE(maxAbs(img.at(2, 2) - glm::vec3(0.1f, 0.1f, 0.12f)), 1.0f / 255.0f);
}

// A triangle lit so that the highlight peaks at its centroid, far from every vertex.
std::string highlightPreset(const char* model) {
    return std::string(R"(
[mesh]
source = "triangle"
[camera]
position = [0.0, -0.3333333, 3.0]
target = [0.0, -0.3333333, 0.0]
[material]
shininess = 64
specular = 0.8
[[lights]]
position = [0.0, -0.3333333, 3.0]
[output]
width = 320
height = 240
[shading]
model = ")") + model + "\"\n";
}

TEST(Shading, PhongShowsAMidTriangleHighlightThatGouraudMisses) {
    Image phong_img = render("highlight_phong", highlightPreset("phong"));
    Image gouraud_img = render("highlight_gouraud", highlightPreset("gouraud"));
    ASSERT_FALSE(phong_img.empty());
    ASSERT_FALSE(gouraud_img.empty());
    glm::vec3 p = phong_img.at(160, 120), g = gouraud_img.at(160, 120);
    // Phong: alpha_s * 1 + diffuse; the peak is present.
    RefMaterial m;
    m.specular = 0.8f;
    std::vector<RefLight> lights = {{{0, -1.0f / 3.0f, 3}}};
    glm::vec3 want = saturate(phong({0, -1.0f / 3.0f, 0}, {0, 0, 1}, {0, -1.0f / 3.0f, 3}, lights, m));
    EXPECT_LE(maxAbs(p - want), kTolerance);
    // Gouraud interpolates vertex colours that have almost no specular term.
    EXPECT_LT(g.b + 0.4f, p.b) << "Gouraud should miss the highlight";
    EXPECT_LT(g.r, p.r);
}

TEST(Shading, FlatShadingIsConstantPerTriangle) {
    // A quad seen face on: two triangles split along the diagonal from
    // bottom-left to top-right, each lit once at its centroid.
    std::string preset = R"(
[mesh]
source = "quad"
[camera]
position = [0.0, 0.0, 3.0]
[[lights]]
position = [-1.5, 1.5, 1.0]
[shading]
model = "flat"
[output]
width = 240
height = 240
)";
    Image img = render("flat_quad", preset);
    ASSERT_FALSE(img.empty());
    RefCamera cam;
    cam.width = cam.height = 240;
    std::set<std::tuple<int, int, int>> lower, upper;
    for (int y = 0; y < 240; ++y)
        for (int x = 0; x < 240; ++x) {
            glm::vec3 o, d;
            cam.ray(x, y, o, d);
            glm::vec3 p = o + d * (-o.z / d.z);
            if (std::fabs(p.x) > 0.97f || std::fabs(p.y) > 0.97f || std::fabs(p.x - p.y) < 0.03f) continue;
            glm::vec3 c = img.at(x, y) * 255.0f;
            (p.x > p.y ? lower : upper).insert({int(c.r), int(c.g), int(c.b)});
        }
    ASSERT_EQ(lower.size(), 1u);
    ASSERT_EQ(upper.size(), 1u);
    EXPECT_NE(*lower.begin(), *upper.begin());
    // Each is the formula at the triangle's centroid with its geometric normal.
    std::vector<RefLight> lights = {{{-1.5f, 1.5f, 1.0f}}};
    glm::vec3 want_lower = saturate(phong({1.0f / 3, -1.0f / 3, 0}, {0, 0, 1}, cam.position, lights, {}));
    auto [r, g, b] = *lower.begin();
    EXPECT_LE(maxAbs(glm::vec3(r, g, b) / 255.0f - want_lower), kTolerance);
}

TEST(Shading, FlatSphereHasAtMostOneColourPerTriangle) {
    Image img = render("flat_sphere", R"(
[mesh]
source = "sphere"
resolution = 8
[shading]
model = "flat"
[output]
width = 320
height = 240
)");
    Image smooth = render("phong_sphere_8", R"(
[mesh]
source = "sphere"
resolution = 8
[output]
width = 320
height = 240
)");
    auto distinct = [](const Image& im) {
        std::set<std::tuple<int, int, int>> s;
        for (size_t i = 0; i < im.rgb.size(); i += 3) s.insert({im.rgb[i], im.rgb[i + 1], im.rgb[i + 2]});
        return s.size();
    };
    // 2 * 8 * 8 = 128 triangles (about half visible) and the background.
    EXPECT_LE(distinct(img), 129u);
    EXPECT_GT(distinct(smooth), 4 * distinct(img));
}

TEST(Shading, OrthographicShowsOrthoHeightWorldUnits) {
    Image img = render("ortho", R"(
[camera]
projection = "orthographic"
ortho_height = 4.0
[mesh]
source = "sphere"
resolution = 128
[output]
width = 200
height = 200
)");
    ASSERT_FALSE(img.empty());
    // Radius 1 of a 4-unit-high view: the sphere spans 50 of 200 pixels from the centre.
    auto is_bg = [&](int x, int y) { return maxAbs(img.at(x, y) - glm::vec3(0.1f, 0.1f, 0.12f)) < 0.01f; };
    EXPECT_FALSE(is_bg(100, 100));
    EXPECT_FALSE(is_bg(100, 53));
    EXPECT_TRUE(is_bg(100, 47));
    EXPECT_TRUE(is_bg(153, 100));
}

TEST(Shading, DebugViews) {
    std::string base = std::string(kSpherePreset) + "[debug]\nview = ";
    RefCamera cam;
    Image normals = render("debug_normals", base + "\"normals\"\n");
    expectSpherePixels(normals, cam, [](glm::vec3, glm::vec3 n) { return 0.5f * n + 0.5f; });
    Image depth = render("debug_depth", base + "\"depth\"\n");
    expectSpherePixels(depth, cam, [](glm::vec3 p, glm::vec3) {
        float z = 3.0f - p.z;  // eye-space depth along the view axis
        return glm::vec3(1.0f - (z - 0.1f) / (100.0f - 0.1f));
    });
    Image uv = render("debug_uv", base + "\"uv\"\n");
    // The seam is at the back: facing the camera u = 0.5 + atan(x, z) / 2 pi, v = 0.5 + asin(y) / pi.
    expectSpherePixels(uv, cam, [](glm::vec3 p, glm::vec3) {
        return glm::vec3(0.5f + std::atan2(p.x, p.z) / (2.0f * float(M_PI)), 0.5f + std::asin(p.y) / float(M_PI), 0.0f);
    }, 4.0f / 255.0f);
}

TEST(Shading, VertexColoursInterpolate) {
    Image img = render("vertex_colors", R"(
[mesh]
source = "triangle"
[material]
use_vertex_color = true
ambient = 1.0
diffuse = 0.0
specular = 0.0
[output]
width = 200
height = 200
)");
    ASSERT_FALSE(img.empty());
    // ambient only: C = C_o; near each corner its own colour dominates.
    RefCamera cam;
    cam.width = cam.height = 200;
    auto pixelOf = [&](glm::vec3 p) {
        glm::mat4 vp = glm::perspective(glm::radians(50.0f), 1.0f, 0.1f, 100.0f) *
                       glm::lookAt(cam.position, cam.target, cam.up);
        glm::vec4 c = vp * glm::vec4(p, 1.0f);
        return glm::ivec2(int((c.x / c.w * 0.5f + 0.5f) * 200), int((0.5f - c.y / c.w * 0.5f) * 200));
    };
    glm::ivec2 red = pixelOf({-0.8f, -0.9f, 0}), blue = pixelOf({0.0f, 0.8f, 0});
    EXPECT_GT(img.at(red.x, red.y).r, 0.8f);
    EXPECT_GT(img.at(blue.x, blue.y).b, 0.8f);
    glm::ivec2 centre = pixelOf({0.0f, -1.0f / 3.0f, 0});
    glm::vec3 c = img.at(centre.x, centre.y);
    EXPECT_NEAR(c.r, 1.0f / 3.0f, 0.02f);
    EXPECT_NEAR(c.g, 1.0f / 3.0f, 0.02f);
    EXPECT_NEAR(c.b, 1.0f / 3.0f, 0.02f);
}

TEST(Shading, RenderingIsDeterministic) {
    Image a = render("determinism_a", kSpherePreset, {"--frames", "3"});
    Image b = render("determinism_b", kSpherePreset, {"--frames", "3"});
    ASSERT_FALSE(a.empty());
    EXPECT_TRUE(a.rgb == b.rgb);
}

TEST(Shading, MsaaSmoothsEdges) {
    // A white, ambient-only cube over the background: without MSAA two
    // colours only; with it the silhouette has intermediate coverage values.
    std::string preset = R"(
[mesh]
source = "cube"
[transform]
rotate = [0, 0, 20]
[material]
ambient = 1.0
diffuse = 0.0
specular = 0.0
color = [1.0, 1.0, 1.0]
[output]
width = 160
height = 120
)";
    auto distinct = [](const Image& im) {
        std::set<std::tuple<int, int, int>> s;
        for (size_t i = 0; i < im.rgb.size(); i += 3) s.insert({im.rgb[i], im.rgb[i + 1], im.rgb[i + 2]});
        return s.size();
    };
    Image plain = render("msaa_off", preset);
    Image msaa = render("msaa_on", preset + std::string("msaa = 4\n"));
    ASSERT_FALSE(plain.empty());
    ASSERT_FALSE(msaa.empty());
    EXPECT_EQ(distinct(plain), 2u);
    EXPECT_GE(distinct(msaa), 4u);
}

}  // namespace
}  // namespace sp::test
