// Textures made in code, and image files read with the rows the renderer expects.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "io/image_loader.h"
#include "texture/procedural_textures.h"

namespace sp {
namespace {

glm::vec3 at(const Image& img, int x, int y) {
    const uint8_t* p = &img.rgba[(size_t(y) * size_t(img.width) + size_t(x)) * 4];
    return glm::vec3(p[0], p[1], p[2]) / 255.0f;
}

TEST(ProceduralTextures, EveryBuiltinExistsForEveryRole) {
    for (const char* name : {"checker", "uv_grid", "bricks", "noise"})
        for (TextureRole role : {TextureRole::Diffuse, TextureRole::Normal, TextureRole::Height, TextureRole::Specular}) {
            auto img = makeProceduralTexture(name, role);
            ASSERT_TRUE(img) << name;
            EXPECT_GT(img->width, 0);
            EXPECT_EQ(img->rgba.size(), size_t(img->width) * size_t(img->height) * 4);
        }
    EXPECT_FALSE(makeProceduralTexture("marble", TextureRole::Diffuse));
}

TEST(ProceduralTextures, CheckerStartsWhiteAtTheBottomLeftAndTiles) {
    Image c = *makeProceduralTexture("checker", TextureRole::Diffuse);
    EXPECT_EQ(at(c, 0, 0), glm::vec3(1.0f));
    EXPECT_EQ(at(c, 32, 0), glm::vec3(0.0f));
    // Tileable: the last texel's cell is the opposite colour of the first's neighbour across the seam.
    EXPECT_NE(at(c, c.width - 1, 0), at(c, 0, 0));
}

TEST(ProceduralTextures, UvGridColumnsChangeHueRowsDoNot) {
    Image g = *makeProceduralTexture("uv_grid", TextureRole::Diffuse);
    // Sample a cell corner area away from lines and labels: column A vs column B differ in hue.
    glm::vec3 a1 = at(g, 4, 4), b1 = at(g, 64 + 4, 4), a2 = at(g, 4, 64 + 4);
    EXPECT_GT(glm::length(a1 - b1), 0.1f);
    // A2 is A1's hue at another brightness: the same ratio between channels.
    EXPECT_NEAR(a1.r / a1.g, a2.r / a2.g, 0.05f);
}

TEST(ProceduralTextures, BricksNormalMapSlopesWithTheHeightMap) {
    Image h = *makeProceduralTexture("bricks", TextureRole::Height);
    Image n = *makeProceduralTexture("bricks", TextureRole::Normal);
    int checked = 0;
    for (int y = 1; y < h.height - 1; y += 3)
        for (int x = 1; x < h.width - 1; x += 3) {
            float dhdx = at(h, x + 1, y).r - at(h, x - 1, y).r;
            float nx = at(n, x, y).r * 2.0f - 1.0f;
            if (std::fabs(dhdx) > 0.1f) {
                // Height rising to +x tilts the normal to -x.
                EXPECT_LT(nx * dhdx, 0.0f) << x << "," << y;
                ++checked;
            } else if (std::fabs(dhdx) == 0.0f && at(h, x, y + 1).r == at(h, x, y - 1).r) {
                EXPECT_NEAR(nx, 0.0f, 0.01f);
            }
        }
    EXPECT_GT(checked, 100);
}

TEST(ProceduralTextures, GradientSkyFacesMatchTheirDirections) {
    auto faces = makeGradientSkybox(16);
    // +Y face is the zenith, -Y the ground; texel centres sample gradientSkyColor.
    for (int f = 0; f < 6; ++f)
        for (int row = 0; row < 16; row += 5)
            for (int x = 0; x < 16; x += 5) {
                glm::vec3 want = gradientSkyColor(cubeFaceDirection(f, (x + 0.5f) / 16, (row + 0.5f) / 16));
                EXPECT_LE(glm::length(at(faces[size_t(f)], x, row) - want), 0.01f);
            }
    EXPECT_GT(at(faces[2], 8, 8).b, at(faces[3], 8, 8).b);
    // The GL table: +X face centre looks along +X; its top row (t = 0) looks up.
    glm::vec3 d = cubeFaceDirection(0, 0.5f, 0.5f);
    EXPECT_NEAR(d.x, 1.0f, 1e-5f);
    EXPECT_GT(cubeFaceDirection(0, 0.5f, 0.0f).y, 0.5f);
}

TEST(ProceduralTextures, MipLevelImagesUseThePalette) {
    Image l3 = makeMipLevelImage(4, 2, 3);
    EXPECT_EQ(at(l3, 3, 1), kMipLevelColors[3]);
    EXPECT_EQ(at(makeMipLevelImage(1, 1, 99), 0, 0), kMipLevelColors.back());
}

TEST(ImageLoader, MissingAndNonImageFilesAreAssetErrors) {
    EXPECT_THROW(loadImageFile("/nonexistent/x.png"), AssetError);
    std::string dir = std::string(SP_TEST_OUTPUT_DIR) + "/image_loader";
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/text.png") << "hello";
    try {
        loadImageFile(dir + "/text.png");
        FAIL() << "no error";
    } catch (const AssetError& e) {
        EXPECT_NE(std::string(e.what()).find("text.png"), std::string::npos);
    }
    EXPECT_THROW(loadImageFile(dir), AssetError);  // a folder
}

}  // namespace
}  // namespace sp
