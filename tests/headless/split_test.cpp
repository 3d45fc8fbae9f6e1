// --split KEY=VALUE: the left half is the preset, the right half the preset with the overrides;
// --split-mode side-by-side: the two whole images next to each other. Each half must be what the
// single renders show, away from the divider and the labels.
#include <gtest/gtest.h>

#include "test_support.h"

namespace sp::test {
namespace {

constexpr int kW = 320, kH = 180;
constexpr int kLabelRows = 40;  // the labels sit in the top rows

Image renderWith(const std::string& name, const std::vector<std::string>& args) {
    const std::string out = scratchDir("split") + "/" + name + ".png";
    std::vector<std::string> all = {"--headless", "--preset", sourceDir() + "/presets/highlight_gouraud_vs_phong.toml",
                                    "--width", std::to_string(kW), "--height", std::to_string(kH), "--out", out};
    all.insert(all.end(), args.begin(), args.end());
    RunResult r = runPlayground(all);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return loadPng(out);
}

// Pixels of `a` from x0 on against `b` from x1 on, `width` columns, below the labels: how many differ.
int differing(const Image& a, int x0, const Image& b, int x1, int width) {
    int n = 0;
    for (int y = kLabelRows; y < a.height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c)
                n += a.rgb[(size_t(y) * a.width + x0 + x) * 3 + c] != b.rgb[(size_t(y) * b.width + x1 + x) * 3 + c];
    return n;
}

TEST(Split, EachHalfIsTheSingleRenderOfItsScene) {
    const Image left = renderWith("single_left", {});
    const Image right = renderWith("single_right", {"--set", "shading.model=gouraud"});
    const Image split = renderWith("split", {"--split", "shading.model=gouraud"});
    ASSERT_EQ(split.width, kW);
    ASSERT_EQ(split.height, kH);
    // The halves meet at W/2, the divider covers W/2 - 1 and W/2.
    EXPECT_EQ(differing(split, 0, left, 0, kW / 2 - 1), 0);
    EXPECT_EQ(differing(split, kW / 2 + 1, right, kW / 2 + 1, kW / 2 - 1), 0);
    // The two scenes differ there (the highlight), so the test can tell the halves apart.
    EXPECT_GT(differing(left, 0, right, 0, kW), 100);
    // The divider: a light column in the middle, full height.
    for (int y = 0; y < kH; y += 17) EXPECT_GT(split.at(kW / 2, y).r, 0.9f) << y;
    // Labels at the top of each half: the split's top rows are not the single renders'.
    int label_pixels = 0;
    for (int y = 0; y < kLabelRows; ++y)
        for (int x = 0; x < kW / 2 - 1; ++x) label_pixels += split.at(x, y) != left.at(x, y);
    EXPECT_GT(label_pixels, 50);
}

TEST(Split, SideBySideIsTwoWholeImages) {
    const Image left = renderWith("sbs_left", {});
    const Image right = renderWith("sbs_right", {"--set", "shading.model=gouraud", "--set", "material.shininess=8"});
    const Image both = renderWith("sbs", {"--split", "shading.model=gouraud", "--split", "material.shininess=8",
                                          "--split-mode", "side-by-side"});
    ASSERT_EQ(both.width, 2 * kW);
    EXPECT_EQ(differing(both, 0, left, 0, kW), 0);
    EXPECT_EQ(differing(both, kW, right, 0, kW), 0);
}

TEST(Split, BadOverridesNameTheOption) {
    const std::string preset = sourceDir() + "/presets/default.toml";
    RunResult unknown = runPlayground({"--headless", "--preset", preset, "--out", scratchDir("split") + "/x.png",
                                       "--split", "shading.modle=gouraud"});
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_NE(unknown.err.find("--split shading.modle: unknown key"), std::string::npos) << unknown.err;
    // A missing asset of the right side: named by --split, or by the preset's [compare] right, never --set.
    RunResult asset = runPlayground({"--headless", "--preset", preset, "--out", scratchDir("split") + "/x.png", "--split",
                                     "mesh.source=\"no_such_model.obj\""});
    EXPECT_EQ(asset.exit_code, 2);
    EXPECT_NE(asset.err.find("--split mesh.source"), std::string::npos) << asset.err;
    EXPECT_EQ(asset.err.find("--set"), std::string::npos) << asset.err;
    const std::string compare = writeFile(scratchDir("split"), "compare_asset.toml",
                                          "[mesh]\nsource = \"cube\"\n[compare]\nright = { \"mesh.source\" = \"no_such_model.obj\" }\n");
    RunResult in_preset = runPlayground({"--headless", "--preset", compare, "--out", scratchDir("split") + "/y.png"});
    EXPECT_EQ(in_preset.exit_code, 2);
    EXPECT_NE(in_preset.err.find("compare_asset.toml: [compare] right: mesh.source"), std::string::npos) << in_preset.err;
    EXPECT_EQ(in_preset.err.find("--set"), std::string::npos) << in_preset.err;
    RunResult all = runPlayground({"--headless", "--all", sourceDir() + "/presets", "--out-dir", scratchDir("split_all"),
                                   "--split", "shading.model=flat"});
    EXPECT_EQ(all.exit_code, 2);
    RunResult mode = runPlayground({"--headless", "--preset", preset, "--out", scratchDir("split") + "/y.png",
                                    "--split", "shading.model=flat", "--split-mode", "diagonal"});
    EXPECT_EQ(mode.exit_code, 2);
}

}  // namespace
}  // namespace sp::test
