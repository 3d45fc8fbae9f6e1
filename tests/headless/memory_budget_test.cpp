// Memory that matches the work (issue #23): textures are decoded to the 8 bits the GPU gets and uploaded
// strip by strip, and a scene's textures and meshes are counted against --scene-memory-limit (default
// 1 GiB) before each is read or built, so that what would take the scene past it is refused by name,
// at the cost of a header.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <zlib.h>

#include "test_support.h"

namespace sp::test {
namespace {

// A PNG of one colour at 16 bits a channel (RGBA), written without holding its texels: one row,
// deflated `height` times. Its 8192x8192 form is 512 MiB of texels and a few hundred KiB of file.
std::string writeFlatPng16(const std::string& dir, const std::string& name, uint32_t side, uint16_t r, uint16_t g,
                           uint16_t b) {
    std::string row(1 + size_t(side) * 8, '\0');
    for (uint32_t x = 0; x < side; ++x) {
        const uint16_t c[4] = {r, g, b, 0xffff};
        for (int k = 0; k < 4; ++k) {
            row[1 + x * 8 + k * 2] = char(c[k] >> 8);
            row[1 + x * 8 + k * 2 + 1] = char(c[k] & 0xff);
        }
    }
    z_stream z{};
    deflateInit2(&z, 1, Z_DEFLATED, 15, 8, Z_RLE);
    std::string idat;
    std::vector<unsigned char> out(1 << 16);
    for (uint32_t y = 0; y <= side; ++y) {
        z.next_in = reinterpret_cast<Bytef*>(row.data());
        z.avail_in = y < side ? uInt(row.size()) : 0;
        const int flush = y < side ? Z_NO_FLUSH : Z_FINISH;
        do {
            z.next_out = out.data();
            z.avail_out = uInt(out.size());
            deflate(&z, flush);
            idat.append(reinterpret_cast<char*>(out.data()), out.size() - z.avail_out);
        } while (z.avail_out == 0);
    }
    deflateEnd(&z);
    auto be32 = [](uint32_t v) {
        return std::string{char(v >> 24), char((v >> 16) & 0xff), char((v >> 8) & 0xff), char(v & 0xff)};
    };
    auto chunk = [&](const std::string& type, const std::string& data) {
        const std::string body = type + data;
        return be32(uint32_t(data.size())) + body +
               be32(uint32_t(crc32(0, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size()))));
    };
    const std::string ihdr = be32(side) + be32(side) + std::string("\x10\x06\0\0\0", 5);
    return writeFile(dir, name, std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", idat) + chunk("IEND", ""));
}

std::vector<uint8_t> grey(int side) { return std::vector<uint8_t>(size_t(side) * size_t(side) * 3, 0x90); }

std::string objectWithTexture(const std::string& file) {
    return "[[objects]]\n[objects.mesh]\nsource = \"cube\"\n[objects.texture]\ndiffuse = \"" + file + "\"\n";
}

}  // namespace

// Issue #23: an 8192x8192 16-bit texture took 1.12 GB (stb's 16-bit image, then an 8-bit copy, then
// the GPU's level 0 and its whole chain again). Decoded to 8 bits row by row into storage of exactly
// its levels, it is the 341 MiB of its chain and a strip.
TEST(MemoryBudget, A16BitTextureOf8192SquaredPeaksUnder600MB) {
    const std::string dir = scratchDir("memory_budget/texture16");
    writeFlatPng16(dir, "big16.png", 8192, 0xC000, 0x4000, 0x2000);
    const std::string preset = writeFile(dir, "p.toml",
                                         "[mesh]\nsource = \"quad\"\n[texture]\ndiffuse = \"big16.png\"\n[material]\n"
                                         "color = [1, 1, 1]\nspecular = 0\n[camera]\nposition = [0, 0, 2]\n");
    MeasuredRun r = runPlaygroundMeasured({"--headless", "--preset", preset, "--out", dir + "/out.png", "--width", "64",
                                           "--height", "64"},
                                          120);
    ASSERT_EQ(r.exit_code, 0) << r.err;
#ifdef SP_SANITIZER_BUILD
    // ASan's shadow (an eighth of what is mapped) and its own allocator's memory come on top: 618 MB
    // in CI. The normal build holds the 600 MB line (437 MB here).
    EXPECT_LT(r.peak_rss_kb, 720 * 1024);
#else
    EXPECT_LT(r.peak_rss_kb, 600 * 1024);
#endif
    // The high byte of each 16-bit channel, 0xC0 : 0x40 : 0x20, scaled alike by the (white, specular-free) light.
    const glm::vec3 c = loadPng(dir + "/out.png").at(32, 32);
    ASSERT_GT(c.b, 0.02f) << c.r << " " << c.g << " " << c.b;
    EXPECT_NEAR(c.r / c.g, 3.0, 0.25) << c.r << " " << c.g << " " << c.b;
    EXPECT_NEAR(c.g / c.b, 2.0, 0.25) << c.r << " " << c.g << " " << c.b;
}

// Each 1000x1000 texture with mipmaps is 5.09 MiB: three fit in 18 MiB, the fourth is refused from its
// header, named with its key, its size and the budget; the objects before it draw as usual.
TEST(MemoryBudget, ATexturePastTheBudgetIsRefusedByItsKeyAndTheBudget) {
    const std::string dir = scratchDir("memory_budget/textures");
    std::string text;
    for (int i = 0; i < 4; ++i) {
        writeImage(dir, "t" + std::to_string(i) + ".png", 1000, 1000,
                   grey(1000));
        text += objectWithTexture("t" + std::to_string(i) + ".png");
    }
    const std::string preset = writeFile(dir, "four.toml", text);
    RunResult r = runPlayground({"--headless", "--preset", preset, "--out", dir + "/out.png", "--width", "64",
                                 "--height", "64", "--scene-memory-limit", "18M"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("objects.3.texture.diffuse: " + dir + "/t3.png: needs 5.1 MiB"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("of the scene memory budget of 18.0 MiB (--scene-memory-limit SIZE raises it)"), std::string::npos)
        << r.err;
    for (int i = 0; i < 3; ++i)
        EXPECT_EQ(r.err.find("objects." + std::to_string(i) + ".texture"), std::string::npos) << r.err;
    // The default budget takes them all.
    RunResult all = runPlayground({"--headless", "--preset", preset, "--out", dir + "/out.png", "--width", "64", "--height", "64"});
    EXPECT_EQ(all.exit_code, 0) << all.err;
}

// A built-in mesh is counted from its resolution before it is built: a sphere at resolution 400 is
// 401^2 vertices and 320,000 triangles, 12.9 MiB; the third of three does not fit in 32 MiB.
TEST(MemoryBudget, AGeneratedMeshIsCountedBeforeItIsBuilt) {
    const std::string dir = scratchDir("memory_budget/meshes");
    std::string text;
    for (int i = 0; i < 3; ++i)
        text += "[[objects]]\n[objects.mesh]\nsource = \"sphere\"\nresolution = " + std::to_string(400 + i) + "\n";
    const std::string preset = writeFile(dir, "spheres.toml", text);
    RunResult r = runPlayground({"--headless", "--preset", preset, "--out", dir + "/out.png", "--width", "64",
                                 "--height", "64", "--scene-memory-limit", "32M"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("objects.2.mesh.source: sphere at resolution 402: its mesh needs 13.0 MiB"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("scene memory budget of 32.0 MiB"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("objects.1.mesh"), std::string::npos) << r.err;
}

// The budget is the scene's, counted anew for each: a batch of presets that each fit renders them all,
// though together they would not.
TEST(MemoryBudget, EachSceneOfABatchHasTheWholeBudget) {
    const std::string dir = scratchDir("memory_budget/batch");
    for (int i = 0; i < 4; ++i)
        writeImage(dir, "t" + std::to_string(i) + ".png", 1000, 1000,
                   grey(1000));
    writeFile(dir, "a.toml", objectWithTexture("t0.png") + objectWithTexture("t1.png"));
    writeFile(dir, "b.toml", objectWithTexture("t2.png") + objectWithTexture("t3.png"));
    RunResult r = runPlayground({"--headless", "--all", dir, "--out-dir", dir + "/out", "--width", "32", "--height", "32",
                                 "--scene-memory-limit", "16M"});
    EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
}

// A skybox's six faces are counted from their headers, together, before any is decoded.
TEST(MemoryBudget, ASkyboxIsCountedFromItsFacesHeaders) {
    const std::string dir = scratchDir("memory_budget/sky");
    std::filesystem::create_directories(dir + "/sky");
    for (const char* face : {"px", "nx", "py", "ny", "pz", "nz"})
        writeImage(dir + "/sky", std::string(face) + ".png", 1024, 1024,
                   grey(1024));
    const std::string preset = writeFile(dir, "sky.toml", "[mesh]\nsource = \"cube\"\n[skybox]\nsource = \"sky\"\n");
    RunResult r = runPlayground({"--headless", "--preset", preset, "--out", dir + "/out.png", "--width", "32",
                                 "--height", "32", "--scene-memory-limit", "16M"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("skybox.source"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("needs 32.0 MiB"), std::string::npos) << r.err;
    RunResult fits = runPlayground({"--headless", "--preset", preset, "--out", dir + "/out.png", "--width", "32",
                                    "--height", "32", "--scene-memory-limit", "64M"});
    EXPECT_EQ(fits.exit_code, 0) << fits.err;
}

TEST(MemoryBudget, ABadLimitIsAUsageError) {
    RunResult r = runPlayground({"--headless", "--preset", sourceDir() + "/presets/default.toml", "--out", "/dev/null",
                                 "--scene-memory-limit", "lots"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--scene-memory-limit lots"), std::string::npos) << r.err;
    RunResult small = runPlayground({"--headless", "--preset", sourceDir() + "/presets/default.toml", "--out", "/dev/null",
                                     "--scene-memory-limit", "1M"});
    EXPECT_EQ(small.exit_code, 2);
    EXPECT_NE(small.err.find("at least 16M"), std::string::npos) << small.err;
}

}  // namespace sp::test
