// A model file's own materials and textures (scene/file_material.h): OBJ+MTL
// and glTF 2.0 (separate files, embedded data URIs, .glb), each pixel checked
// against the texture or colour the file gives. Every render here is
// ambient-only (alpha_d = alpha_s = 0, one white light, alpha_a = 1 unless the
// file says otherwise), so that C = alpha_a C_o exactly: C_o is the texel.
#include <filesystem>

#include <gtest/gtest.h>

#include "test_support.h"

namespace sp::test {
namespace {

namespace fs = std::filesystem;

// The 2x2 texture, top row first: red, green / blue, yellow.
const std::vector<uint8_t> kTexels = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 0};

// Looking straight at the quad [-1,1]^2 (z = 0, facing +Z) in a 64x64 frame: it covers x, y in [16, 48).
std::string framing(const std::string& extra = "") {
    return "[output]\nwidth = 64\nheight = 64\n"
           "[camera]\nprojection = \"orthographic\"\nposition = [0.0, 0.0, 3.0]\northo_height = 4.0\n"
           "[[lights]]\nposition = [0.0, 0.0, 5.0]\n" + extra;
}

const char* kAmbientOnly = "[material]\ndiffuse = 0.0\nspecular = 0.0\n";
const char* kNearest = "[texture]\nmag_filter = \"nearest\"\nmin_filter = \"nearest\"\n";

void expectColor(const Image& img, int x, int y, glm::vec3 want, float tol = 2.5f / 255.0f) {
    const glm::vec3 got = img.at(x, y);
    EXPECT_NEAR(got.r, want.r, tol) << "at " << x << "," << y;
    EXPECT_NEAR(got.g, want.g, tol) << "at " << x << "," << y;
    EXPECT_NEAR(got.b, want.b, tol) << "at " << x << "," << y;
}

// The quad's four quadrants show the texture's four texels (its top-left texel at the quad's top-left).
void expectTexturedQuad(const Image& img, int x0 = 16, int x1 = 48, glm::vec3 factor = glm::vec3(1.0f)) {
    const int xl = x0 + (x1 - x0) / 4, xr = x1 - (x1 - x0) / 4;
    expectColor(img, xl, 24, factor * glm::vec3(1, 0, 0));
    expectColor(img, xr, 24, factor * glm::vec3(0, 1, 0));
    expectColor(img, xl, 40, factor * glm::vec3(0, 0, 1));
    expectColor(img, xr, 40, factor * glm::vec3(1, 1, 0));
}

// Two quads side by side (x in [-2,0] and [0,2]), material "Tex" on the left, "Red" on the right.
std::string twoQuadsObj(const std::string& mtllib) {
    return "mtllib " + mtllib + "\n"
           "v -2 -1 0\nv 0 -1 0\nv 0 1 0\nv -2 1 0\nv 0 -1 0\nv 2 -1 0\nv 2 1 0\nv 0 1 0\n"
           "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
           "usemtl Tex\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n"
           "usemtl Red\nf 5/1 6/2 7/3\nf 5/1 7/3 8/4\n";
}

TEST(ModelMaterials, ObjMtlTexturesWithWindowsPathsAndColoursPerMaterial) {
    const std::string dir = scratchDir("materials_obj");
    fs::create_directories(dir + "/maps");
    writeImage(dir + "/maps", "quad.png", 2, 2, kTexels);
    // Written as Windows tools write them; Kd beside map_Kd does not tint the texture (as Blender draws it).
    writeFile(dir, "two.mtl",
              "newmtl Tex\nKa 1 1 1\nKd 0.5 0.5 0.5\nKs 0 0 0\nmap_Kd .\\maps\\quad.png\n"
              "newmtl Red\nKa 0.5 0.5 0.5\nKd 1 0 0\nKs 0 0 0\n");
    writeFile(dir, "two.obj", twoQuadsObj("two.mtl"));
    const std::string preset = "[mesh]\nsource = \"two.obj\"\nfit = false\n" + std::string(kAmbientOnly) + kNearest +
                               "[camera]\nprojection = \"orthographic\"\nposition = [0.0, 0.0, 3.0]\northo_height = 4.0\n"
                               "[output]\nwidth = 64\nheight = 64\n[[lights]]\nposition = [0.0, 0.0, 5.0]\n";
    writeFile(dir, "two.toml", preset);
    const std::string png = dir + "/two.png";
    RunResult r = runPlayground({"--headless", "--preset", dir + "/two.toml", "--out", png});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
    Image img = loadPng(png);
    // Left quad x in [0, 32): the texture at alpha_a = mean(Ka) = 1.
    expectTexturedQuad(img, 0, 32);
    // Right quad: C = alpha_a C_o = 0.5 (Ka) x (1, 0, 0) (Kd).
    expectColor(img, 48, 32, {0.5f, 0.0f, 0.0f});

    // A key the preset sets wins over the file's, for every material.
    r = runPlayground({"--headless", "--preset", dir + "/two.toml", "--out", png, "--set", "material.ambient=1.0"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    img = loadPng(png);
    expectColor(img, 48, 32, {1.0f, 0.0f, 0.0f});
    expectTexturedQuad(img, 0, 32);

    // materials = "preset": the preset's material for the whole mesh (its default colour, alpha_a 0.1).
    r = runPlayground({"--headless", "--preset", dir + "/two.toml", "--out", png, "--set", "mesh.materials=\"preset\""});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    img = loadPng(png);
    expectColor(img, 16, 32, glm::vec3(0.8f, 0.5f, 0.3f) * 0.1f);
    expectColor(img, 48, 32, glm::vec3(0.8f, 0.5f, 0.3f) * 0.1f);
}

TEST(ModelMaterials, AMissingTextureIsTheCheckerAndAWarningNamingFileAndMaterial) {
    const std::string dir = scratchDir("materials_missing");
    writeFile(dir, "m.mtl", "newmtl Painted\nKd 1 1 1\nmap_Kd nowhere\\gone.png\nnewmtl Red\nKd 1 0 0\n");
    writeFile(dir, "m.obj", twoQuadsObj("m.mtl").replace(twoQuadsObj("m.mtl").find("Tex"), 3, "Painted"));
    writeFile(dir, "m.toml", "[mesh]\nsource = \"m.obj\"\nfit = false\n" + framing(std::string(kAmbientOnly) + "ambient = 1.0\n"));
    RunResult r = runPlayground({"--headless", "--preset", dir + "/m.toml", "--out", dir + "/m.png"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("m.obj: warning: material 'Painted'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("gone.png"), std::string::npos) << r.err;
    Image img = loadPng(dir + "/m.png");
    // The "missing" checker is magenta and black; the other material is unaffected.
    bool magenta = false;
    for (int x = 0; x < 32; ++x) {
        glm::vec3 c = img.at(x, 32);
        magenta |= c.r > 0.9f && c.g < 0.1f && c.b > 0.9f;
    }
    EXPECT_TRUE(magenta);
    expectColor(img, 48, 32, {1.0f, 0.0f, 0.0f});
}

// ---- glTF 2.0, written here: one quad, positions + UVs + indices, one textured material.

std::string base64(const std::string& in) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        uint32_t v = uint32_t(uint8_t(in[i])) << 16 | uint32_t(uint8_t(in[i + 1])) << 8 | uint8_t(in[i + 2]);
        for (int s = 18; s >= 0; s -= 6) out += k[(v >> s) & 63];
    }
    if (i + 1 == in.size()) {
        uint32_t v = uint32_t(uint8_t(in[i])) << 16;
        out += k[(v >> 18) & 63];
        out += k[(v >> 12) & 63];
        out += "==";
    } else if (i + 2 == in.size()) {
        uint32_t v = uint32_t(uint8_t(in[i])) << 16 | uint32_t(uint8_t(in[i + 1])) << 8;
        out += k[(v >> 18) & 63];
        out += k[(v >> 12) & 63];
        out += k[(v >> 6) & 63];
        out += "=";
    }
    return out;
}

template <class T>
void append(std::string& s, const std::vector<T>& v) {
    s.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

// 92 bytes: 4 positions, 4 UVs (glTF's: v = 0 is the image's top row), 6 uint16 indices.
std::string quadGeometry() {
    std::string b;
    append(b, std::vector<float>{-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0});
    append(b, std::vector<float>{0, 1, 1, 1, 1, 0, 0, 0});
    append(b, std::vector<uint16_t>{0, 1, 2, 0, 2, 3});
    return b;
}

// The glTF JSON; `buffer` is the buffers entry, `image` the images entry, `extra_views` more bufferViews.
std::string gltfJson(const std::string& buffer, const std::string& image, const std::string& factor,
                     const std::string& extra_views = "") {
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0,"TEXCOORD_0":1},"indices":2,"material":0}]}],
"materials":[{"name":"Logo","pbrMetallicRoughness":{"baseColorFactor":)" + factor + R"(,"baseColorTexture":{"index":0}}}],
"textures":[{"source":0}],"images":[)" + image + R"(],
"buffers":[)" + buffer + R"(],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":32},
{"buffer":0,"byteOffset":80,"byteLength":12})" + extra_views + R"(],
"accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]},
{"bufferView":1,"componentType":5126,"count":4,"type":"VEC2"},
{"bufferView":2,"componentType":5123,"count":6,"type":"SCALAR"}]})";
}

std::string u32(uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); }

Image renderGltf(const std::string& dir, const std::string& file) {
    writeFile(dir, "g.toml", "[mesh]\nsource = \"" + file + "\"\nfit = false\n" +
                                 framing(std::string(kAmbientOnly) + "ambient = 1.0\n" + kNearest));
    RunResult r = runPlayground({"--headless", "--preset", dir + "/g.toml", "--out", dir + "/g.png"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
    return loadPng(dir + "/g.png");
}

TEST(ModelMaterials, GltfSeparateFilesBaseColourTextureTimesFactor) {
    const std::string dir = scratchDir("materials_gltf");
    writeImage(dir, "logo.png", 2, 2, kTexels);
    writeFile(dir, "quad.bin", quadGeometry());
    writeFile(dir, "quad.gltf",
              gltfJson(R"({"uri":"quad.bin","byteLength":92})", R"({"uri":"logo.png"})", "[0.5, 1.0, 1.0, 1.0]"));
    Image img = renderGltf(dir, "quad.gltf");
    // glTF: C_o = baseColorFactor x texture.
    expectTexturedQuad(img, 16, 48, {0.5f, 1.0f, 1.0f});
}

TEST(ModelMaterials, GltfEmbeddedDataUris) {
    const std::string dir = scratchDir("materials_gltf_embedded");
    const std::string png = readText(writeImage(dir, "logo.png", 2, 2, kTexels));
    fs::remove(dir + "/logo.png");  // only the copy inside the .gltf remains
    writeFile(dir, "quad.gltf",
              gltfJson(R"({"uri":"data:application/octet-stream;base64,)" + base64(quadGeometry()) + R"(","byteLength":92})",
                       R"({"uri":"data:image/png;base64,)" + base64(png) + R"("})", "[1.0, 1.0, 1.0, 1.0]"));
    expectTexturedQuad(renderGltf(dir, "quad.gltf"));
}

TEST(ModelMaterials, GlbWithTheImageInItsBuffer) {
    const std::string dir = scratchDir("materials_glb");
    const std::string png = readText(writeImage(dir, "logo.png", 2, 2, kTexels));
    fs::remove(dir + "/logo.png");
    std::string bin = quadGeometry();
    bin += std::string(4, '\0');  // the image view starts 4-aligned at 96
    bin += png;
    while (bin.size() % 4) bin += '\0';
    std::string json = gltfJson(R"({"byteLength":)" + std::to_string(bin.size()) + "}",
                                R"({"bufferView":3,"mimeType":"image/png"})", "[1.0, 1.0, 1.0, 1.0]",
                                R"(,{"buffer":0,"byteOffset":96,"byteLength":)" + std::to_string(png.size()) + "}");
    while (json.size() % 4) json += ' ';
    std::string glb = "glTF" + u32(2) + u32(uint32_t(12 + 8 + json.size() + 8 + bin.size()));
    glb += u32(uint32_t(json.size())) + "JSON" + json;
    glb += u32(uint32_t(bin.size())) + std::string("BIN\0", 4) + bin;
    writeFile(dir, "quad.glb", glb);
    expectTexturedQuad(renderGltf(dir, "quad.glb"));
}

// ---- Real files nobody here wrote: Debian's assimp-testmodels.

const std::string kModels = "/usr/share/assimp/models";

// How many pixels are within `tol` of `c`.
int countNear(const Image& img, glm::vec3 c, float tol) {
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            glm::vec3 d = glm::abs(img.at(x, y) - c);
            n += d.r < tol && d.g < tol && d.b < tol;
        }
    return n;
}

TEST(ModelMaterials, BoxTexturedVariantsShowTheCesiumLogo) {
    // The logo's sky blue and hill green, read from its PNG (its top middle and bottom middle).
    Image logo = loadPng(kModels + "/glTF2/BoxTextured-glTF/CesiumLogoFlat.png");
    ASSERT_FALSE(logo.empty());
    const glm::vec3 blue = logo.at(logo.width / 2, logo.height / 5), green = logo.at(logo.width / 2, logo.height * 4 / 5);
    ASSERT_GT(blue.b, blue.r);
    ASSERT_GT(green.g, green.b);
    for (const char* file : {"BoxTextured-glTF/BoxTextured.gltf", "BoxTextured-glTF-Embedded/BoxTextured.gltf",
                             "BoxTextured-glTF-Binary/BoxTextured.glb"}) {
        SCOPED_TRACE(file);
        Image img = render(std::string("box_") + std::to_string(std::hash<std::string>()(file) % 1000),
                           "[mesh]\nsource = \"" + kModels + "/glTF2/" + file + "\"\n" +
                               "[material]\nambient = 1.0\ndiffuse = 0.0\nspecular = 0.0\n"
                               "[camera]\nposition = [0.0, 0.0, 2.6]\n[output]\nwidth = 96\nheight = 96\n");
        ASSERT_FALSE(img.empty());
        // The face toward the camera is the logo: both colours, each over many pixels.
        EXPECT_GT(countNear(img, blue, 0.04f), 200);
        EXPECT_GT(countNear(img, green, 0.04f), 200);
    }
}

TEST(ModelMaterials, AMetallicRoughnessTextureIsIgnoredWithAWarning) {
    const std::string dir = scratchDir("materials_mr");
    writeFile(dir, "mr.toml", "[mesh]\nsource = \"" + kModels + "/glTF2/BoxTexcoords-glTF/boxTexcoords.gltf\"\n"
                              "[output]\nwidth = 64\nheight = 48\n");
    RunResult r = runPlayground({"--headless", "--preset", dir + "/mr.toml", "--out", dir + "/mr.png"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("boxTexcoords.gltf: warning: material 'Material': its metallic-roughness texture is ignored"),
              std::string::npos)
        << r.err;
}

TEST(ModelMaterials, PlyStlAndOffHaveNoMaterialsOfTheirOwn) {
    // assimp gives such files a stand-in material; they are drawn with the preset's (docs/models.md).
    for (const char* file : {"PLY/cube.ply", "STL/Spider_ascii.stl", "OFF/Cube.off"}) {
        RunResult r = runPlayground({"--mesh-info", kModels + "/" + file});
        ASSERT_EQ(r.exit_code, 0) << file << ": " << r.err;
        EXPECT_NE(r.out.find("\"materials\": []"), std::string::npos) << file << ":\n" << r.out;
    }
}

TEST(ModelMaterials, SpiderObjFindsItsFiveTexturesWrittenWithBackslashes) {
    const std::string preset = "[mesh]\nsource = \"" + kModels + "/OBJ/spider.obj\"\n"
                               "[camera]\nposition = [0.0, 0.6, 2.4]\n[output]\nwidth = 160\nheight = 120\n";
    const std::string dir = scratchDir("materials_spider");
    writeFile(dir, "spider.toml", preset);
    RunResult r = runPlayground({"--headless", "--preset", dir + "/spider.toml", "--out", dir + "/file.png"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("material '"), std::string::npos) << "a texture was not found:\n" << r.err;
    r = runPlayground({"--headless", "--preset", dir + "/spider.toml", "--out", dir + "/preset.png", "--set",
                       "mesh.materials=\"preset\""});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    Image textured = loadPng(dir + "/file.png"), plain = loadPng(dir + "/preset.png");
    // Plain: one orange-brown hue shaded. Textured: the wood of the legs and the grey body differ from it.
    int differ = 0, drawn = 0;
    for (int y = 0; y < textured.height; ++y)
        for (int x = 0; x < textured.width; ++x) {
            glm::vec3 a = textured.at(x, y), b = plain.at(x, y);
            if (glm::length(b - glm::vec3(0.1f, 0.1f, 0.12f)) < 0.02f) continue;
            ++drawn;
            differ += glm::length(a - b) > 0.08f;
        }
    EXPECT_GT(drawn, 500);
    EXPECT_GT(differ, drawn / 2);
}

}  // namespace
}  // namespace sp::test
