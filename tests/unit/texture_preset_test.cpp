// The texture chapter's preset keys: defaults, every key read, errors with
// their positions, and the round trip through saving.
#include <gtest/gtest.h>

#include "preset_errors.h"
#include "scene/preset.h"

namespace sp {
namespace {

std::string errorText(const std::string& text, const std::vector<Override>& ov = {}) {
    return errorOf(text, ov, "t.toml").what();
}

TEST(TexturePreset, Defaults) {
    Scene s = loadPresetFromString("", "empty.toml");
    EXPECT_EQ(s.objects[0].texture.diffuse, "");
    EXPECT_EQ(s.objects[0].texture.mag_filter, TextureFilter::Linear);
    EXPECT_EQ(s.objects[0].texture.min_filter, TextureFilter::LinearMipmapLinear);
    EXPECT_TRUE(s.objects[0].texture.mipmaps);
    EXPECT_EQ(s.objects[0].texture.anisotropy, 1.0f);
    EXPECT_EQ(s.objects[0].texture.wrap_s, WrapMode::Repeat);
    EXPECT_EQ(s.objects[0].texture.uv_scale, (Vec2{1, 1}));
    EXPECT_FALSE(s.objects[0].normal_map.enabled);
    EXPECT_EQ(s.objects[0].parallax.mode, ParallaxMode::Off);
    EXPECT_EQ(s.skybox.source, "");
    EXPECT_EQ(s.environment.reflect, 0.0f);
}

TEST(TexturePreset, ReadsEveryKey) {
    Scene s = loadPresetFromString(R"(
[texture]
diffuse = "uv_grid"
normal = "bricks"
height = "maps/h.png"
specular = "noise"
mag_filter = "nearest"
min_filter = "nearest_mipmap_linear"
mipmaps = false
lod_bias = -0.5
min_lod = 1
max_lod = 3
anisotropy = 8
wrap_s = "mirrored_repeat"
wrap_t = "clamp_to_border"
border_color = [1, 0.5, 0, 0.25]
uv_scale = [3, 2]
uv_offset = [-1, 0.5]
[normal_map]
enabled = true
strength = 2
[parallax]
mode = "occlusion"
steps = 64
height_scale = 0.1
[skybox]
source = "gradient"
[environment]
reflect = 0.3
[debug]
view = "mip_levels"
)", "t.toml");
    const TextureSettings& t = s.objects[0].texture;
    EXPECT_EQ(t.diffuse, "uv_grid");
    EXPECT_EQ(t.normal, "bricks");
    EXPECT_EQ(t.height, "maps/h.png");
    EXPECT_EQ(t.specular, "noise");
    EXPECT_EQ(t.mag_filter, TextureFilter::Nearest);
    EXPECT_EQ(t.min_filter, TextureFilter::NearestMipmapLinear);
    EXPECT_FALSE(t.mipmaps);
    EXPECT_EQ(t.lod_bias, -0.5f);
    EXPECT_EQ(t.min_lod, 1.0f);
    EXPECT_EQ(t.max_lod, 3.0f);
    EXPECT_EQ(t.anisotropy, 8.0f);
    EXPECT_EQ(t.wrap_s, WrapMode::MirroredRepeat);
    EXPECT_EQ(t.wrap_t, WrapMode::ClampToBorder);
    EXPECT_EQ(t.border_color, (Vec4{1, 0.5f, 0, 0.25f}));
    EXPECT_EQ(t.uv_scale, (Vec2{3, 2}));
    EXPECT_EQ(t.uv_offset, (Vec2{-1, 0.5f}));
    EXPECT_TRUE(s.objects[0].normal_map.enabled);
    EXPECT_EQ(s.objects[0].normal_map.strength, 2.0f);
    EXPECT_EQ(s.objects[0].parallax.mode, ParallaxMode::Occlusion);
    EXPECT_EQ(s.objects[0].parallax.steps, 64);
    EXPECT_EQ(s.objects[0].parallax.height_scale, 0.1f);
    EXPECT_EQ(s.skybox.source, "gradient");
    EXPECT_EQ(s.environment.reflect, 0.3f);
    EXPECT_EQ(s.debug.view, DebugView::MipLevels);
    EXPECT_EQ(loadPresetFromString("[debug]\nview = \"tangents\"\n", "t.toml").debug.view, DebugView::Tangents);
}

TEST(TexturePreset, EveryFilterAndWrapNameReads) {
    for (const char* f : {"nearest", "linear", "nearest_mipmap_nearest", "linear_mipmap_nearest", "nearest_mipmap_linear",
                          "linear_mipmap_linear"}) {
        Scene s = loadPresetFromString(std::string("[texture]\nmin_filter = \"") + f + "\"\n", "t.toml");
        EXPECT_STREQ(toString(s.objects[0].texture.min_filter), f);
    }
    for (const char* w : {"repeat", "mirrored_repeat", "clamp_to_edge", "clamp_to_border"}) {
        Scene s = loadPresetFromString(std::string("[texture]\nwrap_t = \"") + w + "\"\n", "t.toml");
        EXPECT_STREQ(toString(s.objects[0].texture.wrap_t), w);
    }
}

TEST(TexturePreset, RgbBorderColourIsOpaque) {
    Scene s = loadPresetFromString("[texture]\nborder_color = [0.2, 0.4, 0.6]\n", "t.toml");
    EXPECT_EQ(s.objects[0].texture.border_color, (Vec4{0.2f, 0.4f, 0.6f, 1.0f}));
}

TEST(TexturePreset, ErrorsNameFileLineAndKey) {
    EXPECT_EQ(errorText("[texture]\nmag_filter = \"linear_mipmap_linear\"\n").rfind("t.toml:2:", 0), 0u);
    EXPECT_NE(errorText("[texture]\nmag_filter = \"linear_mipmap_linear\"\n").find("texture.mag_filter"), std::string::npos);
    EXPECT_NE(errorText("[texture]\nmin_filter = \"cubic\"\n").find("\"linear_mipmap_linear\""), std::string::npos);
    EXPECT_NE(errorText("[texture]\nwrap_s = \"clamp\"\n").find("texture.wrap_s"), std::string::npos);
    EXPECT_NE(errorText("[texture]\nanisotropy = 0.5\n").find("texture.anisotropy"), std::string::npos);
    EXPECT_NE(errorText("[texture]\nanisotropy = 64\n").find("[1, 16]"), std::string::npos);
    EXPECT_NE(errorText("[texture]\nmin_lod = 4\nmax_lod = 2\n").find("texture.max_lod"), std::string::npos);
    EXPECT_NE(errorText("[texture]\nborder_color = [1, 2, 0]\n").find("texture.border_color"), std::string::npos);
    EXPECT_NE(errorText("[texture]\nuv_scale = [1]\n").find("texture.uv_scale"), std::string::npos);
    EXPECT_NE(errorText("[texture]\ndiffuse = 3\n").find("expected a string"), std::string::npos);
    EXPECT_NE(errorText("[texture]\nfilter = \"nearest\"\n").find("texture.filter: unknown key"), std::string::npos);
    EXPECT_NE(errorText("[parallax]\nsteps = 0\n").find("parallax.steps: must be in [1, 256]"), std::string::npos);
    EXPECT_NE(errorText("[parallax]\nsteps = 257\n").find("parallax.steps"), std::string::npos);
    EXPECT_NE(errorText("[parallax]\nmode = \"relief\"\n").find("\"occlusion\""), std::string::npos);
    EXPECT_NE(errorText("[parallax]\nheight_scale = nan\n").find("finite"), std::string::npos);
    EXPECT_NE(errorText("[environment]\nreflect = 1.5\n").find("environment.reflect"), std::string::npos);
    EXPECT_NE(errorText("[normal_map]\nenabled = 1\n").find("normal_map.enabled"), std::string::npos);
    EXPECT_NE(errorText("[skybox]\nfolder = \"x\"\n").find("skybox.folder: unknown key"), std::string::npos);
    EXPECT_NE(errorText("", {{"texture.wrap_s", "\"tile\""}}).find("--set texture.wrap_s"), std::string::npos);
}

TEST(TexturePreset, SavedPresetLoadsBackToTheSameScene) {
    Scene s = loadPresetFromString(R"(
[texture]
diffuse = "checker"
min_filter = "linear_mipmap_nearest"
anisotropy = 4
wrap_s = "clamp_to_edge"
border_color = [0.1, 0.2, 0.3, 0.4]
uv_scale = [3, 3]
uv_offset = [0.25, -0.5]
lod_bias = 0.7
[normal_map]
enabled = true
strength = 0.6
[parallax]
mode = "steep"
steps = 12
height_scale = 0.07
[skybox]
source = "gradient"
[environment]
reflect = 0.45
)", "t.toml");
    const std::string saved = savePresetToString(s);
    Scene back = loadPresetFromString(saved, "saved.toml");
    EXPECT_EQ(savePresetToString(back), saved);
    EXPECT_EQ(back.objects[0].texture.min_filter, TextureFilter::LinearMipmapNearest);
    EXPECT_EQ(back.objects[0].texture.border_color, (Vec4{0.1f, 0.2f, 0.3f, 0.4f}));
    EXPECT_EQ(back.objects[0].texture.lod_bias, 0.7f);
    EXPECT_EQ(back.objects[0].parallax.steps, 12);
    EXPECT_EQ(back.objects[0].parallax.mode, ParallaxMode::Steep);
    EXPECT_EQ(back.environment.reflect, 0.45f);
    EXPECT_EQ(back.skybox.source, "gradient");
    EXPECT_NE(saved.find("[parallax]"), std::string::npos);
}

}  // namespace
}  // namespace sp
