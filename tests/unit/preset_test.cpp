// Presets: defaults, every key, every error class with its position, --set,
// and the round trip through savePresetToString.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "preset_errors.h"
#include "scene/preset.h"

namespace sp {
namespace {

TEST(Preset, EmptyFileGivesDefaults) {
    Scene s = loadPresetFromString("", "empty.toml");
    EXPECT_EQ(s.camera.position, (Vec3{0, 0, 3}));
    EXPECT_EQ(s.camera.fov_y, 50.0f);
    EXPECT_EQ(s.objects[0].mesh.source, "sphere");
    EXPECT_EQ(s.objects[0].mesh.resolution, 64);
    EXPECT_FALSE(effectiveFit(s.objects[0].mesh));
    EXPECT_EQ(s.objects[0].material.color, (Vec3{0.8f, 0.5f, 0.3f}));
    EXPECT_EQ(s.objects[0].material.shininess, 64.0f);
    EXPECT_EQ(s.shading.model, ShadingModel::Phong);
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_EQ(s.lights[0].position, (Vec3{2, 2, 3}));
    EXPECT_EQ(s.lights[0].color, (Vec3{1, 1, 1}));
    EXPECT_EQ(s.output.width, 1280);
    EXPECT_EQ(s.output.height, 720);
}

TEST(Preset, ReadsEveryKey) {
    Scene s = loadPresetFromString(R"(
title = "T"
description = "D"
[camera]
projection = "orthographic"
position = [1, 2, 5]
target = [0, 1, 0]
up = [0, 1, 0]
fov_y = 60
near = 0.5
far = 50
ortho_height = 3
[mesh]
source = "torus"
resolution = 32
fit = true
[transform]
translate = [1, 0, 0]
rotate = [0, 90, 0]
scale = [2, 2, 2]
[material]
color = [0.1, 0.2, 0.3]
ambient = 0.2
diffuse = 0.6
specular = 0.4
shininess = 8
use_vertex_color = true
[shading]
model = "gouraud"
toon_levels = 3
cull_backfaces = false
wireframe = true
[[lights]]
position = [0, 5, 0]
color = [1, 0, 0]
attenuation_distance = 10
enabled = false
[[lights]]
position = [0, -5, 0]
[fog]
enabled = true
color = [0.5, 0.5, 0.5]
distance = 7
[background]
color = [0, 0, 0]
[output]
width = 64
height = 48
msaa = 4
[debug]
view = "normals"
)", "all.toml");
    EXPECT_EQ(s.title, "T");
    EXPECT_EQ(s.camera.projection, Projection::Orthographic);
    EXPECT_EQ(s.camera.ortho_height, 3.0f);
    EXPECT_EQ(s.objects[0].mesh.source, "torus");
    EXPECT_TRUE(effectiveFit(s.objects[0].mesh));
    EXPECT_EQ(s.objects[0].transform.rotate, (Vec3{0, 90, 0}));
    EXPECT_TRUE(s.objects[0].material.use_vertex_color);
    EXPECT_EQ(s.shading.model, ShadingModel::Gouraud);
    EXPECT_EQ(s.shading.toon_levels, 3);
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_FALSE(s.lights[0].enabled);
    EXPECT_EQ(s.lights[0].attenuation_distance, 10.0f);
    EXPECT_EQ(s.lights[1].color, (Vec3{1, 1, 1}));
    EXPECT_TRUE(s.fog.enabled);
    EXPECT_EQ(s.output.msaa, 4);
    EXPECT_EQ(s.debug.view, DebugView::Normals);
}

TEST(Preset, FilesFitByDefaultBuiltinsDoNot) {
    EXPECT_TRUE(effectiveFit(loadPresetFromString("[mesh]\nsource = \"a.obj\"\n", "p.toml").objects[0].mesh));
    EXPECT_FALSE(effectiveFit(loadPresetFromString("[mesh]\nsource = \"cube\"\n", "p.toml").objects[0].mesh));
    EXPECT_FALSE(effectiveFit(loadPresetFromString("[mesh]\nsource = \"a.obj\"\nfit = false\n", "p.toml").objects[0].mesh));
}

TEST(Preset, EmptyLightListMeansNoLights) {
    EXPECT_TRUE(loadPresetFromString("lights = []\n", "p.toml").lights.empty());
}

TEST(Preset, SyntaxErrorHasLineAndColumn) {
    PresetError e = errorOf("title = \"x\"\n[camera\n");
    EXPECT_EQ(e.line, 2);
    EXPECT_GT(e.column, 0);
    EXPECT_EQ(std::string(e.what()).rfind("p.toml:2:", 0), 0u) << e.what();
}

TEST(Preset, UnknownKeyIsNamedWithItsPosition) {
    PresetError e = errorOf("[fog]\nenabled = true\ndensity = 3\n");
    EXPECT_EQ(std::string(e.what()), "p.toml:3:1: fog.density: unknown key");
    PresetError top = errorOf("colour = 1\n");
    EXPECT_EQ(top.key, "colour");
    PresetError light = errorOf("[[lights]]\nposition = [1,2,3]\n[[lights]]\nbrightness = 2\n");
    EXPECT_EQ(std::string(light.what()), "p.toml:4:1: lights.1.brightness: unknown key");
}

TEST(Preset, WrongTypeIsAnError) {
    PresetError e = errorOf("[material]\nshininess = \"shiny\"\n");
    EXPECT_EQ(std::string(e.what()), "p.toml:2:13: material.shininess: expected a number, got a string");
    EXPECT_EQ(errorOf("[fog]\nenabled = 1\n").key, "fog.enabled");
    EXPECT_EQ(errorOf("[camera]\nposition = [1, 2]\n").key, "camera.position");
    EXPECT_EQ(errorOf("[camera]\nposition = [1, 2, \"z\"]\n").key, "camera.position");
    EXPECT_EQ(errorOf("camera = 3\n").key, "camera");
    EXPECT_EQ(errorOf("[output]\nwidth = 10.5\n").key, "output.width");
    EXPECT_EQ(errorOf("lights = 3\n").key, "lights");
}

TEST(Preset, UnknownEnumValueListsTheChoices) {
    PresetError e = errorOf("[shading]\nmodel = \"blinn\"\n");
    EXPECT_NE(e.message.find("\"flat\", \"gouraud\", \"phong\""), std::string::npos) << e.what();
    EXPECT_EQ(e.line, 2);
}

TEST(Preset, OutOfRangeValuesAreErrors) {
    EXPECT_EQ(errorOf("[material]\nambient = 1.5\n").message, "must be in [0, 1], got 1.5");
    EXPECT_EQ(errorOf("[material]\nshininess = -5\n").key, "material.shininess");
    EXPECT_EQ(errorOf("[camera]\nfov_y = 180\n").key, "camera.fov_y");
    EXPECT_EQ(errorOf("[camera]\nnear = 0\n").key, "camera.near");
    EXPECT_EQ(errorOf("[camera]\nnear = 5\nfar = 2\n").key, "camera.far");
    EXPECT_EQ(errorOf("[camera]\nposition = [0, 0, 0]\n").key, "camera.target");
    EXPECT_EQ(errorOf("[camera]\nup = [0, 0, 1]\n").key, "camera.up");
    EXPECT_EQ(errorOf("[shading]\ntoon_levels = 1\n").key, "shading.toon_levels");
    EXPECT_EQ(errorOf("[output]\nwidth = 0\n").key, "output.width");
    EXPECT_EQ(errorOf("[output]\nmsaa = 3\n").key, "output.msaa");
    EXPECT_EQ(errorOf("[mesh]\nresolution = 100000\n").key, "mesh.resolution");
    EXPECT_EQ(errorOf("[transform]\nscale = [1, 0, 1]\n").key, "transform.scale");
    EXPECT_EQ(errorOf("[fog]\ndistance = 0\n").key, "fog.distance");
    std::string nine;
    for (int i = 0; i < 9; ++i) nine += "[[lights]]\n";
    EXPECT_EQ(errorOf(nine).key, "lights");
}

TEST(Preset, NanAndInfinityAreErrors) {
    PresetError nan = errorOf("[material]\nshininess = nan\n");
    EXPECT_EQ(nan.key, "material.shininess");
    EXPECT_NE(nan.message.find("finite"), std::string::npos);
    EXPECT_EQ(errorOf("[camera]\nposition = [0, inf, 3]\n").key, "camera.position");
    EXPECT_EQ(errorOf("[[lights]]\nattenuation_distance = -inf\n").key, "lights.0.attenuation_distance");
}

TEST(Preset, SetOverridesKeys) {
    Scene s = loadPresetFromString("[shading]\nmodel = \"phong\"\n", "p.toml",
                                   {{"shading.model", "\"gouraud\""}, {"fog.enabled", "true"},
                                    {"lights.0.position", "[1,2,3]"}, {"material.shininess", "8"}});
    EXPECT_EQ(s.shading.model, ShadingModel::Gouraud);
    EXPECT_TRUE(s.fog.enabled);
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_EQ(s.lights[0].position, (Vec3{1, 2, 3}));
    EXPECT_EQ(s.objects[0].material.shininess, 8.0f);
}

TEST(Preset, SetAcceptsABareWordAsAString) {
    Scene s = loadPresetFromString("", "p.toml", {{"shading.model", "gouraud"}});
    EXPECT_EQ(s.shading.model, ShadingModel::Gouraud);
}

TEST(Preset, SetEditsListedLightsAndAppendsOne) {
    std::string two = "[[lights]]\nposition = [1,0,0]\n[[lights]]\nposition = [2,0,0]\n";
    Scene s = loadPresetFromString(two, "p.toml", {{"lights.1.color", "[1,0,0]"}, {"lights.2.position", "[3,0,0]"}});
    ASSERT_EQ(s.lights.size(), 3u);
    EXPECT_EQ(s.lights[1].color, (Vec3{1, 0, 0}));
    EXPECT_EQ(s.lights[1].position, (Vec3{2, 0, 0}));
    EXPECT_EQ(s.lights[2].position, (Vec3{3, 0, 0}));
}

TEST(Preset, SetErrorsNameTheOverride) {
    PresetError range = errorOf("", {{"material.ambient", "7"}});
    EXPECT_TRUE(range.from_override);
    EXPECT_EQ(std::string(range.what()), "--set material.ambient: must be in [0, 1], got 7");
    EXPECT_EQ(std::string(errorOf("", {{"fog.density", "3"}}).what()), "--set fog.density: unknown key");
    EXPECT_TRUE(errorOf("", {{"lights.5.position", "[1,2,3]"}}).from_override);
    EXPECT_TRUE(errorOf("", {{"camera.position", "[1,2"}}).from_override);
    EXPECT_TRUE(errorOf("", {{"shading.model", "\"blinn\""}}).from_override);
    EXPECT_THROW(parseOverride("shading.model"), PresetError);
    Override o = parseOverride("lights.0.position=[1,2,3]");
    EXPECT_EQ(o.key, "lights.0.position");
    EXPECT_EQ(o.value, "[1,2,3]");
}

TEST(Preset, SavedPresetLoadsBackToTheSameScene) {
    Scene s = loadPresetFromString(R"(
title = "round trip"
[camera]
fov_y = 33.3
[material]
color = [0.1, 0.7, 0.3]
[shading]
model = "flat"
toon_levels = 5
[[lights]]
position = [1.5, -2, 0.25]
color = [0.3, 0.2, 0.9]
attenuation_distance = 4.5
[[lights]]
enabled = false
[fog]
enabled = true
)", "p.toml");
    Scene back = loadPresetFromString(savePresetToString(s), "saved.toml");
    EXPECT_EQ(savePresetToString(back), savePresetToString(s));
    EXPECT_EQ(back.camera.fov_y, 33.3f);
    EXPECT_EQ(back.objects[0].material.color, s.objects[0].material.color);
    ASSERT_EQ(back.lights.size(), 2u);
    EXPECT_EQ(back.lights[0].attenuation_distance, 4.5f);
    EXPECT_FALSE(back.lights[1].enabled);
    EXPECT_EQ(back.shading.model, ShadingModel::Flat);
    // Shortest decimals, not 0.10000000149011612.
    EXPECT_NE(savePresetToString(s).find("0.1, 0.7, 0.3"), std::string::npos) << savePresetToString(s);
}

TEST(Preset, SaveIsAtomicAndLeavesNoTemporaryFile) {
    std::string dir = std::string(SP_TEST_OUTPUT_DIR) + "/preset_save";
    std::filesystem::create_directories(dir);
    std::string path = dir + "/saved.toml";
    Scene s;
    s.title = "atomic";
    savePresetFile(s, path);
    EXPECT_EQ(loadPresetFile(path).title, "atomic");
    int files = 0;
    for (auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
    EXPECT_EQ(files, 1);
}

TEST(Preset, CustomShadingAndUniformsRoundTrip) {
    Scene s = loadPresetFromString(R"(
[shading]
model = "custom"
vertex = "a.vert"
fragment = "a.frag"
[uniforms]
wave = 0.5
tint = [1, 0.5, 0]
enabled = true
)", "p.toml");
    EXPECT_EQ(s.shading.model, ShadingModel::Custom);
    EXPECT_EQ(s.shading.fragment, "a.frag");
    ASSERT_EQ(s.uniforms.size(), 3u);
    EXPECT_EQ(s.uniforms["tint"].values, (std::vector<double>{1, 0.5, 0}));
    EXPECT_TRUE(s.uniforms["enabled"].is_bool);
    Scene back = loadPresetFromString(savePresetToString(s), "saved.toml");
    EXPECT_EQ(back.uniforms, s.uniforms);
    EXPECT_EQ(back.shading.vertex, "a.vert");
    EXPECT_EQ(errorOf("[uniforms]\nwave = \"big\"\n").key, "uniforms.wave");
    EXPECT_EQ(errorOf("[uniforms]\nv = [1, 2, 3, 4, 5]\n").key, "uniforms.v");
    EXPECT_EQ(errorOf("[uniforms]\nv = nan\n").key, "uniforms.v");
    EXPECT_EQ(errorOf("[shading]\nmodel = \"custom\"\n").key, "shading.vertex");
}

TEST(Preset, MissingFileIsAnError) {
    EXPECT_THROW(loadPresetFile("/nonexistent/preset.toml"), PresetError);
}

}  // namespace
// [compare] right = { KEY = VALUE }: key paths as --set takes them, each checked as --set checks it,
// written back as they were read.
TEST(PresetCompare, RightKeysAreReadCheckedAndSaved) {
    const Scene s = loadPresetFromString(R"(
[compare]
mode = "side_by_side"
divider = 0.3
right = { "shading.model" = "gouraud", "material.color" = [0.1, 0.2, 0.3], "lights.0.enabled" = false }
)", "c.toml");
    EXPECT_EQ(s.compare.mode, CompareMode::SideBySide);
    EXPECT_FLOAT_EQ(s.compare.divider, 0.3f);
    ASSERT_EQ(s.compare.right.size(), 3u);
    const Scene back = loadPresetFromString(savePresetToString(s), "back.toml");
    EXPECT_EQ(back.compare, s.compare);
    EXPECT_EQ(presetValueText(s, "shading.model").value_or(""), "\"phong\"");
    try {
        loadPresetFromString("[compare]\nright = { \"shading.model\" = \"gouraudd\" }\n", "bad.toml");
        FAIL();
    } catch (const PresetError& e) {
        EXPECT_NE(std::string(e.what()).find("bad.toml:2:29: compare.right.\"shading.model\": expected one of"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW(loadPresetFromString("[compare]\nright = 3\n", "bad.toml"), PresetError);
    EXPECT_THROW(loadPresetFromString("[compare]\ndivider = 1.5\n", "bad.toml"), PresetError);
}

}  // namespace sp
