// Debian's assimp-testmodels: real files nobody here wrote. The valid OBJs
// render framed; the invalid ones render what is valid or fail with exit 2
// and a message, never a crash.
#include <filesystem>

#include <gtest/gtest.h>

#include "test_support.h"

namespace sp::test {
namespace {

namespace fs = std::filesystem;
const char* kModels = "/usr/share/assimp/models";

std::vector<std::string> objFiles(const std::string& sub) {
    std::vector<std::string> out;
    std::error_code ec;
    for (auto& e : fs::directory_iterator(std::string(kModels) + "/" + sub, ec))
        if (e.path().extension() == ".obj") out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

RunResult renderModel(const std::string& obj, const std::string& png) {
    std::string dir = scratchDir("models");
    std::string preset = writeFile(dir, fs::path(obj).stem().string() + ".toml",
                                   "[mesh]\nsource = \"" + obj + "\"\n[output]\nwidth = 160\nheight = 120\n"
                                   "[shading]\ncull_backfaces = false\n"
                                   // Oblique, so that a planar model is not seen edge-on.
                                   "[camera]\nposition = [2.0, 1.5, 2.0]\n");
    return runPlayground({"--headless", "--preset", preset, "--out", png});
}

TEST(Models, ValidObjFilesRenderFramed) {
    auto files = objFiles("OBJ");
    ASSERT_GE(files.size(), 20u) << "assimp-testmodels missing?";
    for (const auto& obj : files) {
        SCOPED_TRACE(obj);
        std::string png = scratchDir("models") + "/" + fs::path(obj).stem().string() + ".png";
        RunResult r = renderModel(obj, png);
        ASSERT_EQ(r.exit_code, 0) << r.err;
        Image img = loadPng(png);
        ASSERT_FALSE(img.empty());
        // Something other than the background is drawn, and it stays inside the frame.
        int drawn = 0, on_border = 0;
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) {
                glm::vec3 c = img.at(x, y);
                bool bg = std::fabs(c.r - 0.1f) < 0.01f && std::fabs(c.g - 0.1f) < 0.01f && std::fabs(c.b - 0.12f) < 0.01f;
                if (bg) continue;
                ++drawn;
                on_border += (x == 0 || y == 0 || x == img.width - 1 || y == img.height - 1) ? 1 : 0;
            }
        // Only a file whose every triangle has zero area may draw nothing, and it says so.
        if (r.err.find("have zero area") == std::string::npos) {
            EXPECT_GT(drawn, 0);
        }
        EXPECT_EQ(on_border, 0);
    }
}

TEST(Models, InvalidObjFilesNeverCrash) {
    auto files = objFiles("invalid");
    ASSERT_FALSE(files.empty());
    for (const auto& obj : files) {
        SCOPED_TRACE(obj);
        RunResult r = renderModel(obj, scratchDir("models") + "/invalid_" + fs::path(obj).stem().string() + ".png");
        EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2) << "exit " << r.exit_code << "\n" << r.err;
        if (r.exit_code == 2) {
            EXPECT_NE(r.err.find(obj), std::string::npos) << r.err;
        }
    }
}

TEST(Models, CorruptFileIsBadInput) {
    std::string dir = scratchDir("models");
    std::string obj = writeFile(dir, "garbage.obj", std::string("v 1 2\nf 1 2 3 4 5\n\x01\x02\x03 nonsense\n"));
    RunResult r = renderModel(obj, dir + "/garbage.png");
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2) << r.err;
    if (r.exit_code == 2) {
        EXPECT_NE(r.err.find("garbage.obj"), std::string::npos) << r.err;
    }
}

}  // namespace
}  // namespace sp::test
