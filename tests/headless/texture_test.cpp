// Textures through the headless program: texels against the GL sampling
// rules (wrap modes, nearest filtering, level of detail), the image loader's
// errors, and properties of the shipped texture presets.
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "reference_shading.h"
#include "reference_texturing.h"
#include "test_support.h"
#include "texture/procedural_textures.h"

namespace sp::test {
namespace {

constexpr float kTolerance = 2.0f / 255.0f;

float maxAbs(const glm::vec3& a) { return std::max({std::fabs(a.x), std::fabs(a.y), std::fabs(a.z)}); }

// A 4x4 texture whose every texel differs: red from the column, green from the row.
RefTexture testTexture() {
    RefTexture t;
    t.width = t.height = 4;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            t.texels.push_back(glm::vec3(float(40 + 60 * i), float(40 + 60 * j), float(230 - 25 * (i + j))) / 255.0f);
    return t;
}

// Writes a RefTexture as an image file (files store the top row first).
std::string writeTexture(const RefTexture& t, const std::string& name, const std::string& format = "png") {
    std::vector<uint8_t> rgb;
    for (int row = 0; row < t.height; ++row)
        for (int i = 0; i < t.width; ++i) {
            glm::vec3 c = t.texel(i, t.height - 1 - row);
            for (int k = 0; k < 3; ++k) rgb.push_back(uint8_t(std::lround(c[k] * 255.0f)));
        }
    return writeImage(scratchDir("textures"), name, t.width, t.height, rgb, format);
}

// The built-in quad filling a square orthographic frame, lit so that the
// pixel is C_o itself: alpha_a = 1, one white light, no diffuse or specular.
std::string flatQuadPreset(int size, const std::string& texture_keys) {
    return "[mesh]\nsource = \"quad\"\n"
           "[camera]\nprojection = \"orthographic\"\nposition = [0, 0, 3]\northo_height = 2\n"
           "[material]\ncolor = [1, 1, 1]\nambient = 1\ndiffuse = 0\nspecular = 0\n"
           "[[lights]]\nposition = [0, 0, 5]\n"
           "[output]\nwidth = " + std::to_string(size) + "\nheight = " + std::to_string(size) + "\n"
           "[texture]\n" + texture_keys;
}

// The texture coordinate at the centre of pixel (x, y) of that frame, before uv_scale/uv_offset.
glm::vec2 quadUv(int x, int y, int size) {
    return {(float(x) + 0.5f) / float(size), 1.0f - (float(y) + 0.5f) / float(size)};
}

struct WrapCase {
    const char* name;
    Wrap wrap;
};

// Every pixel (away from texel edges) is the texel GL_NEAREST picks after wrapping.
void expectNearestTexels(const Image& img, const RefTexture& tex, glm::vec2 scale, glm::vec2 offset, Wrap ws, Wrap wt,
                         glm::vec3 border = glm::vec3(0.0f), float tolerance = kTolerance) {
    ASSERT_FALSE(img.empty());
    int checked = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            glm::vec2 uv = quadUv(x, y, img.width) * scale + offset;
            if (tex.edgeDistance(uv, ws, wt) < 0.1f) continue;
            glm::vec3 want = tex.nearest(uv, ws, wt, border);
            glm::vec3 got = img.at(x, y);
            ASSERT_LE(maxAbs(got - want), tolerance)
                << "pixel (" << x << "," << y << ") uv (" << uv.x << "," << uv.y << ") got " << got.x << "," << got.y
                << "," << got.z << " expected " << want.x << "," << want.y << "," << want.z;
            ++checked;
        }
    EXPECT_GT(checked, img.width * img.height / 2);
}

TEST(Texture, TexelZeroZeroIsTheImagesBottomLeft) {
    RefTexture tex = testTexture();
    std::string path = writeTexture(tex, "orientation.png");
    Image img = render("tex_orientation", flatQuadPreset(64, "diffuse = \"" + path + "\"\nmag_filter = \"nearest\"\n"));
    ASSERT_FALSE(img.empty());
    // Bottom-left pixel: texel (0,0), the file's last row; top-right: texel (3,3), the file's first row.
    EXPECT_LE(maxAbs(img.at(2, 61) - tex.texel(0, 0)), kTolerance);
    EXPECT_LE(maxAbs(img.at(61, 2) - tex.texel(3, 3)), kTolerance);
    expectNearestTexels(img, tex, {1, 1}, {0, 0}, Wrap::Repeat, Wrap::Repeat);
}

class WrapModes : public ::testing::TestWithParam<WrapCase> {};

TEST_P(WrapModes, OutsideTheUnitSquareFollowsTheWrapRule) {
    const WrapCase c = GetParam();
    RefTexture tex = testTexture();
    std::string path = writeTexture(tex, "wrap.png");
    const glm::vec3 border(0.9f, 0.2f, 0.6f);
    Image img = render(std::string("tex_wrap_") + c.name,
                       flatQuadPreset(120, "diffuse = \"" + path + "\"\nmag_filter = \"nearest\"\nmin_filter = \"nearest\"\n" +
                                               "wrap_s = \"" + c.name + "\"\nwrap_t = \"" + c.name + "\"\n" +
                                               "uv_scale = [3, 3]\nborder_color = [0.9, 0.2, 0.6]\n"));
    expectNearestTexels(img, tex, {3, 3}, {0, 0}, c.wrap, c.wrap, border);
}

INSTANTIATE_TEST_SUITE_P(Texture, WrapModes,
                         ::testing::Values(WrapCase{"repeat", Wrap::Repeat}, WrapCase{"mirrored_repeat", Wrap::Mirrored},
                                           WrapCase{"clamp_to_edge", Wrap::ClampEdge},
                                           WrapCase{"clamp_to_border", Wrap::ClampBorder}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Texture, WrapModesAreIndependentPerAxisAndOffsetShifts) {
    RefTexture tex = testTexture();
    std::string path = writeTexture(tex, "wrap_axes.png");
    Image img = render("tex_wrap_axes",
                       flatQuadPreset(120, "diffuse = \"" + path + "\"\nmag_filter = \"nearest\"\nmin_filter = \"nearest\"\n" +
                                               "wrap_s = \"mirrored_repeat\"\nwrap_t = \"clamp_to_edge\"\n" +
                                               "uv_scale = [2, 2]\nuv_offset = [-0.5, -0.5]\n"));
    expectNearestTexels(img, tex, {2, 2}, {-0.5f, -0.5f}, Wrap::Mirrored, Wrap::ClampEdge);
}

// The image properties the issue names, on the shipped wrap presets (uv_grid, uv_scale 3).
TEST(Texture, ShippedWrapPresetsTileMirrorAndClamp) {
    auto renderPreset = [](const std::string& name) {
        std::string out = scratchDir("textures") + "/" + name + ".png";
        RunResult r = runPlayground({"--headless", "--preset", sourceDir() + "/presets/" + name + ".toml", "--out", out});
        EXPECT_EQ(r.exit_code, 0) << r.err;
        return loadPng(out);
    };
    Image repeat = renderPreset("tex_wrap_repeat"), mirrored = renderPreset("tex_wrap_mirrored_repeat"),
          clamp = renderPreset("tex_wrap_clamp_to_edge");
    ASSERT_FALSE(repeat.empty());
    // Find the quad: the rows and columns that differ from the background at the image's corner.
    const glm::vec3 bg = repeat.at(0, 0);
    int x0 = repeat.width, x1 = -1, y0 = repeat.height, y1 = -1;
    for (int y = 0; y < repeat.height; ++y)
        for (int x = 0; x < repeat.width; ++x)
            if (maxAbs(repeat.at(x, y) - bg) > 0.02f) {
                x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
            }
    ASSERT_GT(x1 - x0, 90);
    const int tile = (x1 - x0 + 1) / 3;
    int same_repeat = 0, same_mirror = 0, same_clamp_row = 0, total = 0;
    const int ybase = y1 - tile + 1;  // the bottom row of tiles, in image rows
    for (int y = ybase + 4; y < y1 - 4; y += 3)
        for (int dx = 4; dx < tile - 4; dx += 3) {
            ++total;
            // repeat: tile 2 equals tile 1 at the same offset.
            same_repeat += maxAbs(repeat.at(x0 + tile + dx, y) - repeat.at(x0 + dx, y)) < 0.08f;
            // mirrored: tile 2 is tile 1 read right to left.
            same_mirror += maxAbs(mirrored.at(x0 + tile + dx, y) - mirrored.at(x0 + tile - 1 - dx, y)) < 0.08f;
            // clamp to edge: right of the tile the colour of tile 1's last column holds.
            same_clamp_row += maxAbs(clamp.at(x0 + tile + dx, y) - clamp.at(x0 + 2 * tile + dx, y)) < 0.08f;
        }
    ASSERT_GT(total, 100);
    EXPECT_GT(same_repeat, total * 9 / 10);
    EXPECT_GT(same_mirror, total * 9 / 10);
    EXPECT_GT(same_clamp_row, total * 9 / 10);
    // And the tiles are not all alike: mirrored's second tile differs from repeat's.
    int differ = 0;
    for (int dx = 4; dx < tile - 4; dx += 3) differ += maxAbs(mirrored.at(x0 + tile + dx, y1 - 20) - repeat.at(x0 + tile + dx, y1 - 20)) > 0.1f;
    EXPECT_GT(differ, 5);
}

// Counts the distinct colours of an image and the largest step between neighbours.
struct Smoothness {
    size_t distinct = 0;
    int small_steps = 0;  // red steps between horizontal neighbours of 1 to 10 levels
    int jumps = 0;        // steps of more than 10 levels
};

Smoothness smoothness(const Image& img) {
    std::set<uint32_t> colours;
    Smoothness s;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            size_t i = (size_t(y) * size_t(img.width) + size_t(x)) * 3;
            colours.insert(uint32_t(img.rgb[i]) << 16 | uint32_t(img.rgb[i + 1]) << 8 | img.rgb[i + 2]);
            if (x > 0) {
                int d = std::abs(int(img.rgb[i]) - int(img.rgb[i - 3]));
                s.small_steps += d >= 1 && d <= 10;
                s.jumps += d > 10;
            }
        }
    s.distinct = colours.size();
    return s;
}

TEST(Texture, NearestMagnificationHasHardTexelEdgesLinearHasGradients) {
    RefTexture tex = testTexture();
    std::string path = writeTexture(tex, "magnify.png");
    Image nearest = render("tex_mag_nearest_test", flatQuadPreset(128, "diffuse = \"" + path + "\"\nmag_filter = \"nearest\"\n"));
    Image linear = render("tex_mag_linear_test", flatQuadPreset(128, "diffuse = \"" + path + "\"\nmag_filter = \"linear\"\n"));
    Smoothness n = smoothness(nearest), l = smoothness(linear);
    EXPECT_LE(n.distinct, 16u);  // one colour per texel
    EXPECT_EQ(n.small_steps, 0); // every step between neighbours is 0 or a whole texel's jump
    EXPECT_GT(n.jumps, 0);
    EXPECT_GT(l.distinct, 500u);
    EXPECT_EQ(l.jumps, 0);       // bilinear: no step between neighbours larger than a few levels
    EXPECT_GT(l.small_steps, 128 * 64);
}

// The level a square texture of size T shown on W pixels reads is log2(T / W) (+ lod_bias, clamped to [min_lod, max_lod]).
TEST(Texture, MipLevelViewShowsTheLevelOfDetailFormula) {
    struct Case {
        std::string keys;
        int level;
    };
    // checker: 256^2; the frame: 64 pixels; uv_scale k shows 256 k texels on 64 pixels: lod = log2(4 k).
    const std::vector<Case> cases = {
        {"uv_scale = [1, 1]\n", 2},
        {"uv_scale = [4, 4]\n", 4},
        {"uv_scale = [0.25, 0.25]\n", 0},
        {"uv_scale = [1, 1]\nlod_bias = 1\n", 3},
        {"uv_scale = [4, 4]\nmax_lod = 1\n", 1},
        {"uv_scale = [1, 1]\nmin_lod = 5\n", 5},
    };
    for (size_t i = 0; i < cases.size(); ++i) {
        Image img = render("tex_lod_" + std::to_string(i),
                           flatQuadPreset(64, "diffuse = \"checker\"\nmin_filter = \"nearest_mipmap_nearest\"\n" + cases[i].keys) +
                               "[debug]\nview = \"mip_levels\"\n");
        ASSERT_FALSE(img.empty());
        glm::vec3 want = kMipLevelColors[size_t(cases[i].level)];
        EXPECT_LE(maxAbs(img.at(32, 32) - want), kTolerance) << cases[i].keys << "expected level " << cases[i].level;
        EXPECT_LE(maxAbs(img.at(5, 58) - want), kTolerance) << cases[i].keys;
    }
    // Without mipmaps only level 0 exists, whatever the filter asks.
    RunResult r = runPlayground({"--headless", "--preset",
                                 writeFile(scratchDir("textures"), "nomips.toml",
                                           flatQuadPreset(64, "diffuse = \"checker\"\nmipmaps = false\nuv_scale = [4, 4]\n"
                                                              "min_filter = \"nearest_mipmap_nearest\"\n") +
                                               "[debug]\nview = \"mip_levels\"\n"),
                                 "--out", scratchDir("textures") + "/nomips.png"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("texture.min_filter"), std::string::npos) << "the mipmap filter without mipmaps is reported: " << r.err;
    EXPECT_LE(maxAbs(loadPng(scratchDir("textures") + "/nomips.png").at(32, 32) - kMipLevelColors[0]), kTolerance);
}

// The nearest palette entry to a colour.
int paletteIndex(const glm::vec3& c) {
    int best = 0;
    float best_d = 1e9f;
    for (size_t i = 0; i < kMipLevelColors.size(); ++i) {
        float d = maxAbs(c - kMipLevelColors[i]);
        if (d < best_d) best_d = d, best = int(i);
    }
    return best;
}

Image renderShipped(const std::string& preset, const std::vector<std::string>& extra = {}) {
    std::string out = scratchDir("textures") + "/" + preset + std::to_string(std::hash<std::string>()(
                                                                  [&] { std::string s; for (auto& e : extra) s += e; return s; }())) + ".png";
    std::vector<std::string> args = {"--headless", "--preset", sourceDir() + "/presets/" + preset + ".toml", "--out", out,
                                     "--width", "640", "--height", "360"};
    args.insert(args.end(), extra.begin(), extra.end());
    RunResult r = runPlayground(args);
    EXPECT_EQ(r.exit_code, 0) << preset << ": " << r.err;
    return loadPng(out);
}

TEST(Texture, MipLevelsRiseFromNearToFarOnTheRecedingPlane) {
    Image img = renderShipped("tex_mip_levels", {"--set", "texture.min_filter=\"nearest_mipmap_nearest\""});
    ASSERT_FALSE(img.empty());
    const glm::vec3 bg = img.at(320, 0);
    std::vector<int> levels;
    for (int y = img.height - 1; y >= 0; --y) {
        glm::vec3 c = img.at(320, y);
        if (maxAbs(c - bg) < 0.01f) break;  // the horizon
        levels.push_back(paletteIndex(c));
    }
    ASSERT_GT(levels.size(), 50u);
    for (size_t i = 1; i < levels.size(); ++i) ASSERT_GE(levels[i], levels[i - 1]) << "row " << i << " from the bottom";
    std::set<int> distinct(levels.begin(), levels.end());
    EXPECT_GE(distinct.size(), 5u);
    // Issue #24: level 0 (red) shows too, nearest the camera, where a texel covers a pixel or more.
    EXPECT_EQ(levels.front(), 0);
}

double regionVariance(const Image& img, int y0, int y1) {
    double sum = 0, sum2 = 0;
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = 0; x < img.width; ++x) {
            double v = img.at(x, y).g;
            sum += v, sum2 += v * v, ++n;
        }
    double mean = sum / n;
    return sum2 / n - mean * mean;
}

// The far field: the rows just below the horizon.
int horizonRow(const Image& img) {
    const glm::vec3 bg = img.at(img.width / 2, 0);
    for (int y = 0; y < img.height; ++y)
        if (maxAbs(img.at(img.width / 2, y) - bg) > 0.02f) return y;
    return img.height;
}

TEST(Texture, MipmapsLowerTheFarFieldsVariance) {
    Image on = renderShipped("tex_mipmaps_on"), off = renderShipped("tex_mipmaps_off");
    ASSERT_FALSE(on.empty());
    ASSERT_FALSE(off.empty());
    int h = horizonRow(on);
    ASSERT_LT(h, on.height - 60);
    double v_on = regionVariance(on, h + 4, h + 40), v_off = regionVariance(off, h + 4, h + 40);
    RecordProperty("variance_on_x1e4", int(v_on * 1e4));
    RecordProperty("variance_off_x1e4", int(v_off * 1e4));
    EXPECT_LT(v_on * 4, v_off) << "mipmapped " << v_on << ", not mipmapped " << v_off;
}

TEST(Texture, AnisotropyKeepsTheFarFieldSharperThanTrilinear) {
    Image a1 = renderShipped("tex_anisotropy_1"), a16 = renderShipped("tex_anisotropy_16");
    int h = horizonRow(a1);
    double v1 = regionVariance(a1, h + 10, h + 60), v16 = regionVariance(a16, h + 10, h + 60);
    RecordProperty("variance_aniso1_x1e4", int(v1 * 1e4));
    RecordProperty("variance_aniso16_x1e4", int(v16 * 1e4));
    EXPECT_GT(v16, v1 * 1.5) << "anisotropy 16 should keep more contrast: " << v16 << " vs " << v1;
}

// Where the preset's image differs from its background.
std::vector<bool> coverage(const Image& img) {
    const glm::vec3 bg = img.at(0, 0);
    std::vector<bool> m(size_t(img.width) * size_t(img.height));
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) m[size_t(y) * size_t(img.width) + size_t(x)] = maxAbs(img.at(x, y) - bg) > 0.004f;
    return m;
}

TEST(Texture, NormalMappingChangesShadingButNotTheSilhouette) {
    Image flat = renderShipped("bricks_flat"), mapped = renderShipped("bricks_normal_mapped");
    ASSERT_FALSE(flat.empty());
    std::vector<bool> a = coverage(flat), b = coverage(mapped);
    int covered = 0, silhouette_differs = 0, shading_differs = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        covered += a[i];
        silhouette_differs += a[i] != b[i];
        if (a[i] && b[i]) {
            int x = int(i % size_t(flat.width)), y = int(i / size_t(flat.width));
            shading_differs += maxAbs(flat.at(x, y) - mapped.at(x, y)) > 4.0f / 255.0f;
        }
    }
    ASSERT_GT(covered, 10000);
    EXPECT_LE(silhouette_differs, covered / 1000) << "the quad's outline must not move";
    EXPECT_GT(shading_differs, covered / 5) << "the normal map must change the lighting";
}

// A perspective view of the quad at an angle, a uniform height map and a
// nearest-filtered diffuse texture: each pixel must show the texel at the
// parallax formula's coordinate.
struct ParallaxScene {
    RefCamera cam;
    RefTexture tex = testTexture();
    float h = 200.0f / 255.0f, s = 0.5f;
    std::string preset(const std::string& mode, int steps) {
        std::string diffuse = writeTexture(tex, "parallax_diffuse.png");
        RefTexture height;
        height.width = height.height = 2;
        height.texels.assign(4, glm::vec3(h));
        std::string height_path = writeTexture(height, "parallax_height.png");
        cam.position = {0.8f, 0.9f, 2.2f};
        cam.width = 200, cam.height = 200;
        return "[mesh]\nsource = \"quad\"\n"
               "[camera]\nposition = [0.8, 0.9, 2.2]\n"
               "[material]\ncolor = [1, 1, 1]\nambient = 1\ndiffuse = 0\nspecular = 0\n"
               "[[lights]]\nposition = [0, 0, 5]\n"
               "[output]\nwidth = 200\nheight = 200\n"
               "[texture]\ndiffuse = \"" + diffuse + "\"\nheight = \"" + height_path + "\"\n"
               "mag_filter = \"nearest\"\nmin_filter = \"nearest\"\n"
               "[parallax]\nmode = \"" + mode + "\"\nsteps = " + std::to_string(steps) + "\nheight_scale = " + std::to_string(s) + "\n";
    }
};

// The fraction of the ray's way down, from the top (height 1) at which each mode stops, for height h.
void expectParallax(const std::string& mode, int steps, float (*stop_height)(float h, int steps)) {
    ParallaxScene scene;
    Image img = render("parallax_formula_" + mode + std::to_string(steps), scene.preset(mode, steps));
    ASSERT_FALSE(img.empty());
    const float hs = stop_height(scene.h, steps);
    int checked = 0, shifted = 0;
    for (int y = 0; y < img.height; y += 2)
        for (int x = 0; x < img.width; x += 2) {
            auto p = hitPlaneZ0(scene.cam, x, y);
            if (!p || std::fabs(p->x) > 0.97f || std::fabs(p->y) > 0.97f) continue;
            glm::vec2 uv(0.5f * p->x + 0.5f, 0.5f * p->y + 0.5f);
            // The quad's tangent frame is the world's: T = +X, B = +Y, N = +Z.
            glm::vec3 v = glm::normalize(scene.cam.position - *p);
            glm::vec2 shifted_uv = uv + hs * scene.s * glm::vec2(v.x, v.y) / v.z;
            if (scene.tex.edgeDistance(shifted_uv, Wrap::Repeat, Wrap::Repeat) < 0.15f) continue;
            glm::vec3 want = scene.tex.nearest(shifted_uv, Wrap::Repeat, Wrap::Repeat);
            ASSERT_LE(maxAbs(img.at(x, y) - want), kTolerance)
                << mode << ": pixel (" << x << "," << y << ") uv " << uv.x << "," << uv.y << " -> " << shifted_uv.x << ","
                << shifted_uv.y;
            ++checked;
            shifted += maxAbs(scene.tex.nearest(uv, Wrap::Repeat, Wrap::Repeat) - want) > 0.01f;
        }
    EXPECT_GT(checked, 1500);
    EXPECT_GT(shifted, checked / 10) << "the scene must shift enough texels to test anything";
}

TEST(Parallax, OffsetShiftsTexelsByTheFormula) {
    // uv' = uv + h s V.xy / V.z
    expectParallax("offset", 1, [](float h, int) { return h; });
}

TEST(Parallax, SteepStopsAtTheFirstLayerBelowTheHeightField) {
    // Layers at heights 1 - k/N; the march stops at the first k with 1 - k/N <= h.
    expectParallax("steep", 8, [](float h, int n) {
        int k = int(std::ceil((1.0f - h) * float(n) - 1e-4f));
        return 1.0f - float(k) / float(n);
    });
}

TEST(Parallax, OcclusionInterpolatesToTheTrueHeight) {
    // Between the last two layers the line meets a flat height field exactly at h.
    expectParallax("occlusion", 8, [](float h, int) { return h; });
}

double meanAbsDifference(const Image& a, const Image& b) {
    double sum = 0;
    for (size_t i = 0; i < a.rgb.size(); ++i) sum += std::abs(int(a.rgb[i]) - int(b.rgb[i]));
    return sum / double(a.rgb.size());
}

TEST(Parallax, MoreSteepStepsConverge) {
    Image s4 = renderShipped("parallax_steep_4"), s8 = renderShipped("parallax_steep_8"),
          s32 = renderShipped("parallax_steep_32"), s64 = renderShipped("parallax_steep_64");
    ASSERT_FALSE(s4.empty());
    double coarse = meanAbsDifference(s4, s8), fine = meanAbsDifference(s32, s64);
    RecordProperty("diff_4_8_x1000", int(coarse * 1000));
    RecordProperty("diff_32_64_x1000", int(fine * 1000));
    EXPECT_GT(coarse, 0.0);
    EXPECT_LT(fine, coarse / 2) << "4 vs 8 steps: " << coarse << ", 32 vs 64: " << fine;
}

TEST(Parallax, ModesDifferFromEachOtherAndFromOff) {
    Image off = renderShipped("parallax_off"), offset = renderShipped("parallax_offset"),
          occlusion = renderShipped("parallax_occlusion");
    EXPECT_GT(meanAbsDifference(off, offset), 1.0);
    EXPECT_GT(meanAbsDifference(offset, occlusion), 1.0);
}

TEST(Skybox, IsBehindEverythingAndShowsTheGradientSky) {
    const std::string sphere = "[mesh]\nsource = \"sphere\"\n[output]\nwidth = 160\nheight = 120\n";
    Image plain = render("sky_none", sphere);
    Image sky = render("sky_gradient", sphere + "[skybox]\nsource = \"gradient\"\n");
    ASSERT_FALSE(plain.empty());
    ASSERT_FALSE(sky.empty());
    const glm::vec3 bg = plain.at(0, 0);
    RefCamera cam;
    cam.width = 160, cam.height = 120;
    int sphere_pixels = 0, sky_pixels = 0;
    for (int y = 0; y < plain.height; ++y)
        for (int x = 0; x < plain.width; ++x) {
            if (maxAbs(plain.at(x, y) - bg) > 0.004f) {
                ++sphere_pixels;
                // The sphere covers the sky entirely (its silhouette pixels blend nothing: no MSAA).
                ASSERT_LE(maxAbs(sky.at(x, y) - plain.at(x, y)), 1.0f / 255.0f) << x << "," << y;
            } else {
                ++sky_pixels;
                glm::vec3 o, d;
                cam.ray(x, y, o, d);
                ASSERT_LE(maxAbs(sky.at(x, y) - gradientSkyColor(d)), 4.0f / 255.0f) << "sky pixel " << x << "," << y;
            }
        }
    EXPECT_GT(sphere_pixels, 1000);
    EXPECT_GT(sky_pixels, 5000);
}

TEST(Environment, ReflectionMixesTheSkyInTheMirrorDirection) {
    const std::string preset = "[mesh]\nsource = \"sphere\"\nresolution = 256\n[output]\nwidth = 160\nheight = 120\n"
                               "[skybox]\nsource = \"gradient\"\n[environment]\nreflect = ";
    Image mirror = render("env_mirror", preset + "1.0\n");
    Image half = render("env_half", preset + "0.5\n");
    Image none = render("env_none", preset + "0.0\n");
    ASSERT_FALSE(mirror.empty());
    RefCamera cam;
    cam.width = 160, cam.height = 120;
    int checked = 0;
    for (int y = 0; y < 120; y += 3)
        for (int x = 0; x < 160; x += 3) {
            auto p = hitSphere(cam, x, y, glm::vec3(0.0f), 1.0f);
            if (!p) continue;
            glm::vec3 n = glm::normalize(*p);
            glm::vec3 v = glm::normalize(cam.position - *p);
            if (glm::dot(n, v) < 0.4f) continue;
            // C = (1 - k) C + k sky(R), R = reflect(-V, N)
            glm::vec3 r = glm::reflect(-v, n);
            // Just below the horizon the sky darkens fastest: there the tessellated sphere's
            // normals (off by ~0.005 rad) move the colour by more than the tolerance.
            if (r.y > -0.4f && r.y < 0.05f) continue;
            glm::vec3 sky = gradientSkyColor(r);
            ASSERT_LE(maxAbs(mirror.at(x, y) - sky), 6.0f / 255.0f) << x << "," << y;
            ASSERT_LE(maxAbs(half.at(x, y) - saturate(0.5f * none.at(x, y) + 0.5f * sky)), 6.0f / 255.0f) << x << "," << y;
            ++checked;
        }
    EXPECT_GT(checked, 300);
}

TEST(Texture, DiffuseTimesMaterialIsTheSurfaceColourOfTheLightingFormula) {
    RefTexture tex = testTexture();
    std::string path = writeTexture(tex, "lit.png");
    // Full Phong on the orthographic quad; the eye is the camera position.
    std::string preset = "[mesh]\nsource = \"quad\"\n"
                         "[camera]\nprojection = \"orthographic\"\nposition = [0, 0, 3]\northo_height = 2\n"
                         "[material]\ncolor = [1.0, 0.5, 0.8]\nambient = 0.2\ndiffuse = 0.6\nspecular = 0.5\nshininess = 16\n"
                         "[[lights]]\nposition = [0.5, 0.8, 1.5]\n"
                         "[output]\nwidth = 96\nheight = 96\n"
                         "[texture]\ndiffuse = \"" + path + "\"\nspecular = \"" + path + "\"\nmag_filter = \"nearest\"\n";
    Image img = render("tex_lit", preset);
    ASSERT_FALSE(img.empty());
    int checked = 0;
    for (int y = 0; y < 96; y += 2)
        for (int x = 0; x < 96; x += 2) {
            glm::vec2 uv = quadUv(x, y, 96);
            if (tex.edgeDistance(uv, Wrap::Repeat, Wrap::Repeat) < 0.1f) continue;
            glm::vec3 texel = tex.nearest(uv, Wrap::Repeat, Wrap::Repeat);
            RefMaterial m;
            m.color = texel * glm::vec3(1.0f, 0.5f, 0.8f);  // C_o = texture x material.color
            m.ambient = 0.2f, m.diffuse = 0.6f, m.shininess = 16.0f;
            m.specular = 0.5f * texel.r;                     // the specular map (red) scales alpha_s
            glm::vec3 p(2.0f * uv.x - 1.0f, 2.0f * uv.y - 1.0f, 0.0f);
            glm::vec3 want = saturate(phong(p, {0, 0, 1}, {0, 0, 3}, {{{0.5f, 0.8f, 1.5f}}}, m));
            ASSERT_LE(maxAbs(img.at(x, y) - want), 3.0f / 255.0f) << x << "," << y;
            ++checked;
        }
    EXPECT_GT(checked, 1000);
}

TEST(Texture, FlatAndGouraudShowTheTextureToo) {
    RefTexture tex = testTexture();
    std::string path = writeTexture(tex, "models.png");
    for (const char* model : {"flat", "gouraud"}) {
        Image img = render(std::string("tex_model_") + model,
                           flatQuadPreset(64, "diffuse = \"" + path + "\"\nmag_filter = \"nearest\"\n") +
                               "[shading]\nmodel = \"" + model + "\"\n");
        expectNearestTexels(img, tex, {1, 1}, {0, 0}, Wrap::Repeat, Wrap::Repeat);
    }
}

TEST(Texture, UvDebugViewShowsWrappedCoordinates) {
    for (const WrapCase& c : {WrapCase{"repeat", Wrap::Repeat}, WrapCase{"mirrored_repeat", Wrap::Mirrored},
                              WrapCase{"clamp_to_edge", Wrap::ClampEdge}}) {
        Image img = render(std::string("tex_debug_uv_") + c.name,
                           flatQuadPreset(60, std::string("wrap_s = \"") + c.name + "\"\nwrap_t = \"" + c.name +
                                                  "\"\nuv_scale = [3, 3]\nuv_offset = [-1, -1]\n") +
                               "[debug]\nview = \"uv\"\n");
        ASSERT_FALSE(img.empty());
        for (int y = 1; y < 60; y += 4)
            for (int x = 1; x < 60; x += 4) {
                glm::vec2 uv = quadUv(x, y, 60) * 3.0f - 1.0f;
                glm::vec3 want(wrapCoordinate(uv.x, c.wrap), wrapCoordinate(uv.y, c.wrap), 0.0f);
                ASSERT_LE(maxAbs(img.at(x, y) - want), kTolerance) << c.name << " " << x << "," << y;
            }
    }
}

TEST(Texture, TangentDebugViewShowsDpDu) {
    // The quad's u runs along +X: colour 0.5 T + 0.5 = (1, 0.5, 0.5); turned 90 degrees about Z, T = +Y.
    Image a = render("tangents_quad", flatQuadPreset(32, "") + "[debug]\nview = \"tangents\"\n");
    Image b = render("tangents_turned", flatQuadPreset(32, "") + "[transform]\nrotate = [0, 0, 90]\n[debug]\nview = \"tangents\"\n");
    EXPECT_LE(maxAbs(a.at(16, 16) - glm::vec3(1.0f, 0.5f, 0.5f)), kTolerance);
    EXPECT_LE(maxAbs(b.at(16, 16) - glm::vec3(0.5f, 1.0f, 0.5f)), kTolerance);
}

TEST(Texture, TangentsFollowTheSphereAroundItsAxis) {
    // On the sphere T = dp/du runs around +Y: horizontal everywhere, along -+Z at the right-hand side (x > 0)
    // and along +-X in front. Colour 0.5 T + 0.5.
    Image img = render("tangents_sphere", "[mesh]\nsource = \"sphere\"\n[output]\nwidth = 120\nheight = 120\n"
                                          "[debug]\nview = \"tangents\"\n");
    ASSERT_FALSE(img.empty());
    RefCamera cam;
    cam.width = cam.height = 120;
    int checked = 0;
    for (int y = 10; y < 110; y += 5)
        for (int x = 10; x < 110; x += 5) {
            auto p = hitSphere(cam, x, y, glm::vec3(0.0f), 1.0f);
            if (!p || std::fabs(p->y) > 0.8f) continue;
            glm::vec3 t = 2.0f * img.at(x, y) - 1.0f;
            // Perpendicular to the normal, horizontal, tangent to the circle of latitude.
            glm::vec3 around = glm::normalize(glm::vec3(-p->z, 0.0f, p->x));
            EXPECT_NEAR(t.y, 0.0f, 0.03f) << x << "," << y;
            EXPECT_GT(std::fabs(glm::dot(t, around)), 0.95f) << x << "," << y;
            ++checked;
        }
    EXPECT_GT(checked, 50);
}

TEST(Texture, EveryImageFormatLoads) {
    RefTexture tex = testTexture();
    for (const char* format : {"png", "bmp", "tga", "jpg"}) {
        std::string path = writeTexture(tex, std::string("format.") + format, format);
        Image img = render(std::string("tex_format_") + format,
                           flatQuadPreset(64, "diffuse = \"" + path + "\"\nmag_filter = \"nearest\"\n"));
        // JPEG is lossy: its texels come back within a few levels.
        expectNearestTexels(img, tex, {1, 1}, {0, 0}, Wrap::Repeat, Wrap::Repeat, glm::vec3(0.0f),
                            std::string(format) == "jpg" ? 24.0f / 255.0f : kTolerance);
    }
}

TEST(Texture, HdrImagesLoadAsFloatTexels) {
    // Left column (0.25, 0.5, 0.75), right column 2.0 everywhere: above 1 the output saturates.
    std::vector<float> rgb;
    for (int row = 0; row < 2; ++row) rgb.insert(rgb.end(), {0.25f, 0.5f, 0.75f, 2.0f, 2.0f, 2.0f});
    std::string path = writeHdrImage(scratchDir("textures"), "radiance.hdr", 2, 2, rgb);
    Image img = render("tex_hdr", flatQuadPreset(32, "diffuse = \"" + path + "\"\nmag_filter = \"nearest\"\n"));
    ASSERT_FALSE(img.empty());
    EXPECT_LE(maxAbs(img.at(4, 16) - glm::vec3(0.25f, 0.5f, 0.75f)), kTolerance);
    EXPECT_LE(maxAbs(img.at(28, 16) - glm::vec3(1.0f)), kTolerance);
}

RunResult renderWithTexture(const std::string& name, const std::string& texture_path) {
    std::string dir = scratchDir("textures");
    std::string preset = writeFile(dir, name + ".toml", flatQuadPreset(32, "diffuse = \"" + texture_path + "\"\n"));
    return runPlayground({"--headless", "--preset", preset, "--out", dir + "/" + name + ".render.png"});
}

TEST(TextureErrors, MissingFileExitsTwoNamingIt) {
    RunResult r = renderWithTexture("missing", "no_such_texture.png");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("no_such_texture.png"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("texture.diffuse"), std::string::npos) << r.err;
}

TEST(TextureErrors, CorruptAndTruncatedFilesExitTwo) {
    std::string dir = scratchDir("textures");
    RunResult garbage = renderWithTexture("garbage", writeFile(dir, "garbage.png", "this is not an image"));
    EXPECT_EQ(garbage.exit_code, 2);
    EXPECT_NE(garbage.err.find("garbage.png"), std::string::npos) << garbage.err;
    // A real PNG cut off after its header: the size is readable, the pixels are not.
    std::string whole = readText(writeTexture(testTexture(), "whole.png"));
    RunResult cut = renderWithTexture("truncated", writeFile(dir, "truncated.png", whole.substr(0, 40)));
    EXPECT_EQ(cut.exit_code, 2);
    EXPECT_NE(cut.err.find("truncated.png"), std::string::npos) << cut.err;
    EXPECT_NE(cut.err.find("corrupt"), std::string::npos) << cut.err;
}

// A PNG signature and IHDR chunk claiming w x h: stb reads sizes from the header alone.
std::string pngHeader(uint32_t w, uint32_t h) {
    std::string s = "\x89PNG\r\n\x1a\n";
    auto be32 = [&](uint32_t v) {
        for (int k = 3; k >= 0; --k) s += char((v >> (8 * k)) & 0xff);
    };
    be32(13);
    s += "IHDR";
    be32(w);
    be32(h);
    s += std::string("\x08\x06\x00\x00\x00", 5);
    be32(0);  // CRC: stb does not check it
    return s;
}

TEST(TextureErrors, OversizedImagesAreRefusedBeforeDecoding) {
    std::string dir = scratchDir("textures");
    for (auto [w, h] : {std::pair<uint32_t, uint32_t>{20000, 16}, {12000, 12000}}) {
        std::string name = "huge_" + std::to_string(w) + "x" + std::to_string(h);
        RunResult r = renderWithTexture(name, writeFile(dir, name + ".png", pngHeader(w, h)));
        EXPECT_EQ(r.exit_code, 2) << r.err;
        EXPECT_NE(r.err.find(std::to_string(w) + "x" + std::to_string(h)), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("limit"), std::string::npos) << r.err;
    }
}

TEST(TextureErrors, BadSkyboxFolderExitsTwo) {
    std::string dir = scratchDir("textures") + "/half_sky";
    std::filesystem::create_directories(dir);
    writeTexture(testTexture(), "half_sky/px.png");
    std::string preset = writeFile(scratchDir("textures"), "half_sky.toml", "[skybox]\nsource = \"half_sky\"\n");
    RunResult r = runPlayground({"--headless", "--preset", preset, "--out", scratchDir("textures") + "/half_sky.png"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("nx"), std::string::npos) << r.err;
}

TEST(Skybox, FolderFacesLandOnTheirCubeSides) {
    // Six single-colour faces: looking along -Z shows nz, looking up shows py.
    std::string dir = scratchDir("textures") + "/six_sky";
    std::filesystem::create_directories(dir);
    const std::map<std::string, glm::vec3> colours = {{"px", {1, 0, 0}}, {"nx", {0, 1, 1}}, {"py", {0, 1, 0}},
                                                      {"ny", {1, 0, 1}}, {"pz", {0, 0, 1}}, {"nz", {1, 1, 0}}};
    for (const auto& [face, c] : colours) {
        RefTexture t;
        t.width = t.height = 8;
        t.texels.assign(64, c);
        writeTexture(t, "six_sky/" + face + ".png");
    }
    std::string base = "[mesh]\nsource = \"sphere\"\n[transform]\nscale = [0.01, 0.01, 0.01]\n[skybox]\nsource = \"six_sky\"\n"
                       "[output]\nwidth = 32\nheight = 32\n[camera]\nposition = [0, 0, 3]\n";
    std::string preset_dir = scratchDir("textures");
    auto look = [&](const std::string& name, const std::string& target, const std::string& up) {
        std::string preset = writeFile(preset_dir, name + ".toml", base + "target = " + target + "\nup = " + up + "\n");
        std::string out = preset_dir + "/" + name + ".png";
        RunResult r = runPlayground({"--headless", "--preset", preset, "--out", out});
        EXPECT_EQ(r.exit_code, 0) << r.err;
        return loadPng(out).at(2, 2);
    };
    EXPECT_LE(maxAbs(look("sky_forward", "[0, 0, 0]", "[0, 1, 0]") - colours.at("nz")), kTolerance);
    EXPECT_LE(maxAbs(look("sky_right", "[5, 0, 3]", "[0, 1, 0]") - colours.at("px")), kTolerance);
    EXPECT_LE(maxAbs(look("sky_up", "[0, 5, 3]", "[0, 0, -1]") - colours.at("py")), kTolerance);
    EXPECT_LE(maxAbs(look("sky_back", "[0, 0, 8]", "[0, 1, 0]") - colours.at("pz")), kTolerance);
}

}  // namespace
}  // namespace sp::test
