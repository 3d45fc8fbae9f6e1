// Every shipped preset renders, and each one shows something.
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
        if (e.path().extension() != ".toml") continue;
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

}  // namespace
}  // namespace sp::test
