// The pixel inspector (--probe): its numbers are trustworthy only if the colour it evaluates from
// them is the colour the frame shows. For every shipped preset, 20 random pixels are probed and
// the inspector's final colour is compared with the framebuffer's, within 1/255 per channel.
#include <array>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "batch/json.h"
#include "reference_shading.h"
#include "test_support.h"

namespace sp::test {
namespace {

namespace fs = std::filesystem;

// The few fields of one --probe entry these tests read, from the output parsed by a strict JSON reader.
struct Probe {
    std::string hit, shading_model, evaluated_at, text;
    bool evaluated = false;
    std::vector<double> final_255, framebuffer, barycentric, p, n, sum;
    json::Json entry;
};

// A number, a list of numbers, or a term's "value"; empty for null or a missing key.
std::vector<double> numbersOf(const json::Json& entry, const std::string& key) {
    std::vector<double> out;
    if (!entry.contains(key)) return out;
    json::Json v = entry.at(key);
    if (v.is_object() && v.contains("value")) v = v.at("value");
    if (v.is_number()) return {v.get<double>()};
    if (v.is_array())
        for (const json::Json& x : v) out.push_back(x.get<double>());
    return out;
}

std::string stringOf(const json::Json& entry, const std::string& key) {
    return entry.contains(key) && entry.at(key).is_string() ? entry.at(key).get<std::string>() : std::string();
}

std::vector<Probe> parseProbes(const std::string& text) {
    std::vector<Probe> out;
    json::Json all;
    try {
        all = json::parse(text);
    } catch (const json::ParseError& e) {
        ADD_FAILURE() << "--probe's output is not JSON: " << e.what() << "\n" << text;
        return out;
    }
    for (const json::Json& e : all) {
        Probe p;
        p.entry = e;
        p.text = json::write(e);
        p.hit = stringOf(e, "hit");
        p.shading_model = stringOf(e, "shading_model");
        p.evaluated_at = stringOf(e, "evaluated_at");
        p.evaluated = e.value("evaluated", false);
        p.final_255 = numbersOf(e, "final_255");
        p.framebuffer = numbersOf(e, "framebuffer");
        p.barycentric = numbersOf(e, "barycentric");
        p.p = numbersOf(e, "p");
        p.n = numbersOf(e, "n");
        p.sum = numbersOf(e, "sum");
        out.push_back(p);
    }
    return out;
}

std::vector<Probe> probe(const std::string& preset, const std::vector<std::pair<int, int>>& pixels,
                         const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {"--headless", "--preset", preset};
    args.insert(args.end(), extra.begin(), extra.end());
    for (auto [x, y] : pixels) args.insert(args.end(), {"--probe", std::to_string(x) + "," + std::to_string(y)});
    RunResult r = runPlayground(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return parseProbes(r.out);
}

std::vector<std::string> shippedPresets() {
    std::vector<std::string> names;
    // Hidden files are other tests' temporaries (a preset copied beside the shipped ones while they run).
    for (auto& e : fs::directory_iterator(sourceDir() + "/presets"))
        if (e.path().extension() == ".toml" && e.path().filename().string()[0] != '.')
            names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

class EveryPreset : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPreset, InspectorColourEqualsTheFramebuffer) {
    const std::string preset = sourceDir() + "/presets/" + GetParam() + ".toml";
    const int w = 320, h = 180;
    std::mt19937 rng(uint32_t(std::hash<std::string>{}(GetParam())));
    std::vector<std::pair<int, int>> pixels;
    for (int i = 0; i < 20; ++i) pixels.push_back({int(rng() % w), int(rng() % h)});
    const std::vector<Probe> probes =
        probe(preset, pixels, {"--width", std::to_string(w), "--height", std::to_string(h)});
    ASSERT_EQ(probes.size(), pixels.size());
    int compared = 0;
    for (size_t i = 0; i < probes.size(); ++i) {
        const Probe& p = probes[i];
        SCOPED_TRACE("pixel " + std::to_string(pixels[i].first) + "," + std::to_string(pixels[i].second) + p.text);
        ASSERT_EQ(p.framebuffer.size(), 3u);
        ASSERT_EQ(p.final_255.size(), 3u);
        if (!p.evaluated) continue;  // a custom shader's or the mip_levels view's colour is not the formulas'
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(p.final_255[size_t(c)], p.framebuffer[size_t(c)], 1.0);
        ++compared;
    }
    ::testing::Test::RecordProperty("compared", compared);
}

INSTANTIATE_TEST_SUITE_P(Shipped, EveryPreset, ::testing::ValuesIn(shippedPresets()),
                         [](const auto& info) {
                             std::string name = info.param;  // gtest names: letters, digits and '_'
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

// The numbers themselves against the course's formulas, computed here independently (reference_shading.h):
// a sphere lit by one light, probed at its centre, where p and n are known.
TEST(Inspector, NumbersAtTheSphereCentreAreTheFormulas) {
    const std::string dir = scratchDir("inspector_centre");
    const std::string preset = writeFile(dir, "s.toml", R"(
[mesh]
source = "sphere"
resolution = 128
[output]
width = 321
height = 241
[[lights]]
position = [0.5, 1.0, 4.0]
color = [1.0, 0.9, 0.8]
)");
    for (const char* model : {"phong", "gouraud", "flat"}) {
        SCOPED_TRACE(model);
        const std::vector<Probe> probes = probe(preset, {{160, 120}}, {"--set", std::string("shading.model=") + model});
        ASSERT_EQ(probes.size(), 1u);
        const Probe& p = probes[0];
        EXPECT_EQ(p.hit, "object");
        EXPECT_EQ(p.shading_model, model);
        EXPECT_EQ(p.evaluated_at, std::string(model) == "phong" ? "fragment"
                                  : std::string(model) == "gouraud" ? "vertices" : "face");
        ASSERT_EQ(p.p.size(), 3u);
        EXPECT_NEAR(p.p[2], 1.0, 2e-3);  // the sphere's front pole
        ASSERT_EQ(p.barycentric.size(), 3u);
        EXPECT_NEAR(p.barycentric[0] + p.barycentric[1] + p.barycentric[2], 1.0, 1e-4);
        for (double b : p.barycentric) EXPECT_GE(b, -1e-3);
        EXPECT_NEAR(p.final_255[0], p.framebuffer[0], 1.0);
        if (std::string(model) == "phong") {
            RefMaterial m;
            const glm::vec3 want = phong({0, 0, 1}, {0, 0, 1}, {0, 0, 3}, {{{0.5f, 1.0f, 4.0f}, {1.0f, 0.9f, 0.8f}}}, m);
            ASSERT_EQ(p.sum.size(), 3u);
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(p.sum[size_t(c)], want[c], 5e-3);
        }
    }
}

// A matrix of the probe's "matrices", by rows.
glm::mat4 matrixOf(const json::Json& entry, const std::string& key) {
    glm::mat4 m(0.0f);
    const json::Json& rows = entry.at("matrices").at(key);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m[c][r] = rows.at(size_t(r)).at(size_t(c)).get<float>();
    return m;
}

// The transformation chain the probe reports is GLM's: Model = T R S, look-at, perspective, their product,
// and each vertex through it to the window.
TEST(Inspector, MatricesAreTheCoursesAndGlms) {
    const std::string dir = scratchDir("inspector_matrices");
    const std::string preset = writeFile(dir, "m.toml", R"(
[mesh]
source = "cube"
[transform]
translate = [0.2, -0.1, 0.3]
rotate = [20, 35, 10]
scale = [1.2, 0.8, 1.0]
[camera]
position = [1.0, 1.5, 4.0]
target = [0.1, 0.0, 0.0]
fov_y = 40
near = 0.5
far = 50
[output]
width = 300
height = 200
)");
    const std::vector<Probe> probes = probe(preset, {{150, 100}});
    ASSERT_EQ(probes.size(), 1u);
    ASSERT_EQ(probes[0].hit, "object");
    const json::Json& t = probes[0].entry;
    const glm::mat4 model = glm::translate(glm::mat4(1.0f), {0.2f, -0.1f, 0.3f}) *
                            glm::rotate(glm::mat4(1.0f), glm::radians(10.0f), {0, 0, 1}) *
                            glm::rotate(glm::mat4(1.0f), glm::radians(35.0f), {0, 1, 0}) *
                            glm::rotate(glm::mat4(1.0f), glm::radians(20.0f), {1, 0, 0}) *
                            glm::scale(glm::mat4(1.0f), {1.2f, 0.8f, 1.0f});
    const glm::mat4 view = glm::lookAt(glm::vec3(1.0f, 1.5f, 4.0f), glm::vec3(0.1f, 0.0f, 0.0f), glm::vec3(0, 1, 0));
    const glm::mat4 projection = glm::perspective(glm::radians(40.0f), 300.0f / 200.0f, 0.5f, 50.0f);
    const std::pair<const char*, glm::mat4> want[] = {
        {"model", model}, {"view", view}, {"projection", projection}, {"mvp", projection * view * model}};
    for (const auto& [key, m] : want) {
        const glm::mat4 got = matrixOf(t, key);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) EXPECT_NEAR(got[c][r], m[c][r], 1e-5) << key << " row " << r << " column " << c;
    }
    // The first vertex's window position, by GLM, against the trace.
    ASSERT_TRUE(t.contains("vertices"));
    const json::Json& first = t.at("vertices").at(0);
    const std::vector<double> local = numbersOf(first, "local"), window = numbersOf(first, "window");
    ASSERT_EQ(local.size(), 3u);
    ASSERT_EQ(window.size(), 3u);
    const glm::vec3 projected =
        glm::project(glm::vec3(local[0], local[1], local[2]), view * model, projection, glm::vec4(0, 0, 300, 200));
    EXPECT_NEAR(window[0], projected.x, 1e-3);
    EXPECT_NEAR(window[1], projected.y, 1e-3);
    EXPECT_NEAR(window[2], projected.z, 1e-5);
}

// Pixels outside the image, and malformed coordinates, are bad input.
TEST(Inspector, ProbeArgumentsAreChecked) {
    const std::string preset = sourceDir() + "/presets/default.toml";
    RunResult outside = runPlayground({"--headless", "--preset", preset, "--width", "64", "--height", "32", "--probe", "64,0"});
    EXPECT_EQ(outside.exit_code, 2);
    EXPECT_NE(outside.err.find("--probe 64,0: outside the 64x32 image"), std::string::npos) << outside.err;
    RunResult bad = runPlayground({"--headless", "--preset", preset, "--probe", "12;4"});
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_NE(bad.err.find("expected X,Y"), std::string::npos) << bad.err;
    // With --out the image is still written, and its pixel is the one reported.
    const std::string out = scratchDir("inspector_out") + "/o.png";
    RunResult both = runPlayground({"--headless", "--preset", preset, "--width", "64", "--height", "32", "--probe",
                                    "32,16", "--out", out});
    ASSERT_EQ(both.exit_code, 0) << both.err;
    const Image img = loadPng(out);
    ASSERT_FALSE(img.empty());
    const std::vector<Probe> probes = parseProbes(both.out);
    ASSERT_EQ(probes.size(), 1u);
    const glm::vec3 c = img.at(32, 16);
    EXPECT_NEAR(probes[0].framebuffer[0], c.r * 255.0f, 0.5);
    EXPECT_NEAR(probes[0].framebuffer[1], c.g * 255.0f, 0.5);
}

}  // namespace
}  // namespace sp::test

namespace sp::test {
namespace {

// Issue #24: on the sky the inspector gives the direction through the pixel, the cube face and the texel
// the lookup reads, and the colour the frame has there (it once gave the clear colour, and a false
// z-fighting note). The direction at the frame's centre is the camera's own (target - position); the
// face and (s, t) are the GL specification's table, written out here again.
TEST(Inspector, OnTheSkyItGivesTheDirectionTheFaceAndTheTexel) {
    const std::string preset = sourceDir() + "/presets/skybox.toml";
    // Three sky pixels: top left, top centre (above the torus), bottom left.
    const std::vector<Probe> probes = probe(preset, {{100, 100}, {480, 40}, {20, 500}}, {"--width", "960", "--height", "540"});
    ASSERT_EQ(probes.size(), 3u);
    for (const Probe& p : probes) {
        SCOPED_TRACE(p.text);
        ASSERT_EQ(p.hit, "background");
        ASSERT_TRUE(p.entry.contains("sky"));
        EXPECT_TRUE(p.evaluated);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(p.final_255[size_t(c)], p.framebuffer[size_t(c)], 1.0);
        EXPECT_EQ(p.text.find("z-fighting"), std::string::npos);
        const json::Json& sky = p.entry.at("sky");
        const std::vector<double> d = numbersOf(sky, "direction"), st = numbersOf(sky, "st");
        ASSERT_EQ(d.size(), 3u);
        EXPECT_NEAR(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), 1.0, 1e-5);
        // The major axis, and (s, t) = ((sc / |ma| + 1) / 2, (tc / |ma| + 1) / 2).
        const int axis = std::fabs(d[0]) >= std::fabs(d[1]) && std::fabs(d[0]) >= std::fabs(d[2]) ? 0
                         : std::fabs(d[1]) >= std::fabs(d[2])                                    ? 1
                                                                                                  : 2;
        const bool positive = d[size_t(axis)] >= 0.0;
        const char* names[3][2] = {{"-X", "+X"}, {"-Y", "+Y"}, {"-Z", "+Z"}};
        EXPECT_EQ(stringOf(sky, "face"), names[axis][positive ? 1 : 0]);
        const double ma = std::fabs(d[size_t(axis)]);
        double sc = 0, tc = 0;
        if (axis == 0) sc = positive ? -d[2] : d[2], tc = -d[1];
        if (axis == 1) sc = d[0], tc = positive ? d[2] : -d[2];
        if (axis == 2) sc = positive ? d[0] : -d[0], tc = -d[1];
        EXPECT_NEAR(st[0], (sc / ma + 1.0) / 2.0, 1e-5);
        EXPECT_NEAR(st[1], (tc / ma + 1.0) / 2.0, 1e-5);
        const std::vector<double> texel = numbersOf(sky, "texel");
        const double size = sky.at("face_size").get<double>();
        EXPECT_EQ(texel[0], std::min(size - 1, std::floor(st[0] * size)));
        EXPECT_EQ(texel[1], std::min(size - 1, std::floor(st[1] * size)));
        // The gradient sky is smooth: the texel is within a few levels of the filtered colour.
        const std::vector<double> colour = numbersOf(sky, "texel_color");
        ASSERT_EQ(colour.size(), 3u);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(colour[size_t(c)] * 255.0, p.framebuffer[size_t(c)], 6.0);
    }
    // The camera looks from (0, 0.3, 3.2) at the origin: through the top-centre pixel the direction is
    // above that, on the same vertical plane (x = 0 up to half a pixel).
    const std::vector<double> top = numbersOf(probes[1].entry.at("sky"), "direction");
    const double forward_y = -0.3 / std::sqrt(0.09 + 3.2 * 3.2);
    EXPECT_NEAR(top[0], 0.0, 2e-3);
    EXPECT_GT(top[1], forward_y);
    EXPECT_LT(top[2], 0.0);
}

}  // namespace
}  // namespace sp::test

namespace sp::test {
namespace {

// Issue #24: the barycentric coordinates are shown as the notes define them, ratios of the areas of the
// sub-triangles facing each vertex (p1, p2, p3 the triangle's vertices in order), in world space. The
// areas are computed here from the probe's own world positions.
TEST(Inspector, BarycentricsAreTheRatiosOfTheSubTriangleAreas) {
    const std::vector<Probe> probes = probe(sourceDir() + "/presets/compare_gouraud_phong.toml", {{640, 300}, {600, 500}});
    ASSERT_EQ(probes.size(), 2u);
    for (const Probe& p : probes) {
        SCOPED_TRACE(p.text);
        ASSERT_EQ(p.hit, "object");
        const json::Json& vs = p.entry.at("vertices");
        ASSERT_EQ(vs.size(), 3u);
        std::array<glm::dvec3, 3> v;
        for (size_t k = 0; k < 3; ++k) {
            const std::vector<double> w = numbersOf(vs.at(k), "world");
            v[k] = glm::dvec3(w[0], w[1], w[2]);
        }
        const glm::dvec3 q(p.p[0], p.p[1], p.p[2]);
        auto area = [](glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) { return 0.5 * glm::length(glm::cross(b - a, c - a)); };
        const double whole = area(v[0], v[1], v[2]);
        const double sub[3] = {area(q, v[1], v[2]), area(v[0], q, v[2]), area(v[0], v[1], q)};
        const json::Json& areas = p.entry.at("barycentric_areas");
        EXPECT_NEAR(areas.at("A").get<double>(), whole, 1e-4);
        const char* names[3] = {"A1", "A2", "A3"};
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(areas.at(names[k]).get<double>(), sub[k], 1e-4);
            EXPECT_NEAR(p.barycentric[size_t(k)], sub[k] / whole, 1e-3) << "barycentric " << k;
        }
        EXPECT_NE(stringOf(areas, "formula").find("α = A₁ / A"), std::string::npos);
    }
}

}  // namespace
}  // namespace sp::test

namespace sp::test {
namespace {

glm::dvec3 vec3Of(const json::Json& o, const std::string& key) {
    const std::vector<double> v = numbersOf(o, key);
    return v.size() == 3 ? glm::dvec3(v[0], v[1], v[2]) : glm::dvec3(0.0);
}

// Issue #24: normal mapping is shown step by step (the texel, n_tangent, T, B, N, the TBN product) and
// parallax with h, V_tangent and the offset. Each step is recomputed here from the steps before it and
// compared with what the GPU drew: the mapped normal with the probe's n, the shifted uv with its uv_parallax.
TEST(Inspector, NormalMappingAndParallaxAreShownStepByStep) {
    const std::vector<Probe> mapped = probe(sourceDir() + "/presets/bricks_normal_mapped.toml", {{640, 360}, {500, 300}});
    for (const Probe& p : mapped) {
        SCOPED_TRACE(p.text);
        ASSERT_TRUE(p.entry.contains("normal_map"));
        const json::Json& k = p.entry.at("normal_map");
        const glm::dvec3 texel = vec3Of(k, "texel"), nt = vec3Of(k, "n_tangent"), t = vec3Of(k, "T"), b = vec3Of(k, "B"),
                         n = vec3Of(k, "N");
        const double w = k.at("handedness").get<double>();
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(nt[c], 2.0 * texel[c] - 1.0, 1e-5);  // strength 1
        EXPECT_NEAR(glm::dot(t, n), 0.0, 1e-4);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(b[c], w * glm::cross(n, t)[c], 1e-4);
        const glm::dvec3 mapped_n = glm::normalize(nt.x * t + nt.y * b + nt.z * n);
        const glm::dvec3 drawn = vec3Of(p.entry, "n");
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(vec3Of(k, "n")[c], mapped_n[c], 1e-4);
            EXPECT_NEAR(drawn[c], mapped_n[c], 2e-3) << "the shader's mapped normal";
        }
    }
    // The left half: parallax_offset compares offset (left) with occlusion (right).
    const std::vector<Probe> shifted = probe(sourceDir() + "/presets/parallax_offset.toml", {{400, 420}, {520, 540}});
    for (const Probe& p : shifted) {
        SCOPED_TRACE(p.text);
        ASSERT_TRUE(p.entry.contains("parallax"));
        const json::Json& k = p.entry.at("parallax");
        EXPECT_EQ(stringOf(k, "mode"), "offset");
        const double h = k.at("h").get<double>(), s = k.at("height_scale").get<double>();
        const glm::dvec3 v = vec3Of(k, "V_tangent");
        EXPECT_NEAR(glm::length(v), 1.0, 1e-4);
        const std::vector<double> uv = numbersOf(p.entry, "uv"), shifted_uv = numbersOf(p.entry, "uv_parallax");
        ASSERT_EQ(uv.size(), 2u);
        ASSERT_EQ(shifted_uv.size(), 2u);
        for (int c = 0; c < 2; ++c) EXPECT_NEAR(shifted_uv[size_t(c)], uv[size_t(c)] + h * s * v[c] / v.z, 2e-4) << "uv' = uv + h s V.xy / V.z";
    }
}

}  // namespace
}  // namespace sp::test
