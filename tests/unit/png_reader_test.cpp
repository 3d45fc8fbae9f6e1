// PNGs are decoded by libpng row by row (io/png_reader.h) where stb_image decoded them whole: every
// kind of PNG must give the texels stb gave, in both row orders, and the decode must hold no more than
// the strip of rows it hands on.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <stb/stb_image.h>

#include "io/image_loader.h"

namespace fs = std::filesystem;
using namespace sp;

namespace {

std::vector<uint8_t> stbTexels(const std::string& path, bool flip, int& w, int& h) {
    int c = 0;
    stbi_set_flip_vertically_on_load(flip ? 1 : 0);
    stbi_uc* data = stbi_load(path.c_str(), &w, &h, &c, 4);
    stbi_set_flip_vertically_on_load(0);
    if (!data) return {};
    std::vector<uint8_t> out(data, data + size_t(w) * size_t(h) * 4);
    stbi_image_free(data);
    return out;
}

void expectSameAsStb(const std::string& path) {
    for (ImageRows order : {ImageRows::BottomUp, ImageRows::TopDown}) {
        int w = 0, h = 0;
        const std::vector<uint8_t> want = stbTexels(path, order == ImageRows::BottomUp, w, h);
        if (want.empty()) continue;  // stb cannot read it either (an Apple CgBI PNG): nothing to compare
        const Image got = loadImageFile(path, order);
        ASSERT_EQ(got.width, w) << path;
        ASSERT_EQ(got.height, h) << path;
        EXPECT_TRUE(got.rgba == want) << path;
    }
}

// Counts what the sink is handed: strips, never more rows than a strip holds at once.
struct StripCounter : ImageSink {
    int width = 0, height = 0, strips = 0, largest = 0, rows_seen = 0, next_first = -1;
    void begin(int w, int h, bool) override { width = w, height = h, next_first = h; }
    void rows(int first, int count, const void*) override {
        ++strips;
        largest = std::max(largest, count);
        rows_seen += count;
        EXPECT_EQ(first + count, next_first);  // bottom-up: each strip lies just below the last
        next_first = first;
    }
};

}  // namespace

TEST(PngReader, EveryPngOfAssimpsTestModelsDecodesAsStbDecodedIt) {
    int n = 0;
    for (const auto& e : fs::recursive_directory_iterator("/usr/share/assimp/models")) {
        std::string ext = e.path().extension().string();
        for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
        if (ext != ".png" || !e.is_regular_file()) continue;
        expectSameAsStb(e.path().string());
        ++n;
    }
    EXPECT_GE(n, 30);
}

// Every colour type and depth libpng is asked to expand: palette (with transparency), grey at 1, 2, 4,
// 8 and 16 bits, grey with alpha, RGB and RGBA at 16 bits, and an interlaced file.
TEST(PngReader, EveryColourTypeAndDepthMatchesStb) {
    const fs::path d = fs::path(SP_TEST_OUTPUT_DIR) / "png_reader";
    fs::create_directories(d);
    const std::string src = "-size 67x41 gradient:red-blue -fill '#2a7' -draw 'circle 30,20 30,5'";
    const std::vector<std::pair<std::string, std::string>> kinds = {
        {"palette", "-colors 17 PNG8:"},
        {"palette_alpha", "-alpha set -channel A -evaluate set 40% +channel -colors 9 PNG8:"},
        {"grey1", "-colorspace Gray -depth 1 -define png:bit-depth=1 -define png:color-type=0 PNG:"},
        {"grey2", "-colorspace Gray -depth 2 -define png:bit-depth=2 -define png:color-type=0 PNG:"},
        {"grey4", "-colorspace Gray -depth 4 -define png:bit-depth=4 -define png:color-type=0 PNG:"},
        {"grey8", "-colorspace Gray -depth 8 -define png:color-type=0 PNG:"},
        {"grey16", "-colorspace Gray -depth 16 -define png:color-type=0 PNG:"},
        {"grey_alpha", "-colorspace Gray -alpha set -channel A -evaluate set 70% +channel -define png:color-type=4 PNG:"},
        {"rgb16", "-depth 16 PNG48:"},
        {"rgba16", "-alpha set -channel A -evaluate set 55% +channel -depth 16 PNG64:"},
        {"interlaced", "-interlace PNG PNG24:"},
    };
    for (const auto& [name, args] : kinds) {
        const std::string out = (d / (name + ".png")).string();
        const std::string cmd = "convert " + src + " " + args + out;
        ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
        expectSameAsStb(out);
    }
}

TEST(PngReader, RowsArriveInStripsNotAsOneImage) {
    const fs::path d = fs::path(SP_TEST_OUTPUT_DIR) / "png_reader";
    fs::create_directories(d);
    const std::string out = (d / "tall.png").string();
    // 1024 x 4096 RGBA: 16 MiB of texels, over the reader's 4 MiB strips.
    ASSERT_EQ(std::system(("convert -size 1024x4096 gradient:white-black -alpha set PNG32:" + out).c_str()), 0);
    StripCounter counter;
    decodeImageFile(out, counter);
    EXPECT_EQ(counter.rows_seen, 4096);
    EXPECT_EQ(counter.next_first, 0);
    EXPECT_GE(counter.strips, 4);
    EXPECT_LE(counter.largest, 1024);
}
