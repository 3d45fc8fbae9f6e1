// Every shipped preset renders, and each one shows something.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "test_support.h"

namespace sp::test {
namespace {

namespace fs = std::filesystem;

TEST(Presets, EveryShippedPresetRenders) {
    std::string out = scratchDir("presets");
    RunResult r = runPlayground({"--headless", "--all", sourceDir() + "/presets", "--out-dir", out,
                                 "--width", "320", "--height", "180"});
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    int count = 0;
    for (auto& e : fs::directory_iterator(sourceDir() + "/presets")) {
        // Hidden files are other tests' temporaries (objects_test.cpp copies a preset beside the shipped
        // ones while it runs): they may appear after the batch listed the folder.
        if (e.path().extension() != ".toml" || e.path().filename().string()[0] == '.') continue;
        ++count;
        SCOPED_TRACE(e.path().string());
        Image img = loadPng(out + "/" + e.path().stem().string() + ".png");
        ASSERT_FALSE(img.empty());
        std::set<std::tuple<int, int, int>> colours;
        for (size_t i = 0; i < img.rgb.size(); i += 3) colours.insert({img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]});
        EXPECT_GE(colours.size(), 2u) << "a blank image";
    }
    EXPECT_GE(count, 8);
}

// The presets written before scenes had [[objects]] render as they did then:
// tests/golden/presets holds them at 64x36 as the playground of commit 6d8fc30
// (one mesh, no schema) drew them on Mesa 22.3.6 llvmpipe. Tolerance: 2/255 per
// channel on every pixel (the same driver gives 0). A change meant to change
// pictures regenerates them with scripts/regenerate_preset_goldens.sh.
TEST(Presets, ShippedPresetsRenderAsTheirGoldens) {
    const std::string golden = sourceDir() + "/tests/golden/presets";
    const std::string out = scratchDir("presets_golden");
    RunResult r = runPlayground({"--headless", "--all", sourceDir() + "/presets", "--out-dir", out,
                                 "--width", "64", "--height", "36"});
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    int compared = 0;
    for (auto& e : fs::directory_iterator(golden)) {
        if (e.path().extension() != ".png") continue;
        SCOPED_TRACE(e.path().filename().string());
        Image want = loadPng(e.path().string()), got = loadPng(out + "/" + e.path().filename().string());
        ASSERT_FALSE(want.empty());
        ASSERT_EQ(got.width, want.width);
        ASSERT_EQ(got.height, want.height);
        int worst = 0;
        for (size_t i = 0; i < got.rgb.size(); ++i) worst = std::max(worst, std::abs(int(got.rgb[i]) - int(want.rgb[i])));
        EXPECT_LE(worst, 2);
        ++compared;
    }
    EXPECT_GE(compared, 48);
}

}  // namespace
}  // namespace sp::test
