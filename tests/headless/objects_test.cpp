// Scenes of several objects, rendered: occlusion and draw order, the depth
// test and its functions, the depth buffer's formula, instancing, per-object
// materials and shading, --set addressing, --save-preset round trips, the
// normals formula on a mesh of our own, and every shipped preset in the
// [[objects]] form.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "scene/preset.h"
#include "test_support.h"

namespace sp::test {
namespace {

namespace fs = std::filesystem;

constexpr float kTolerance = 2.0f / 255.0f;

// An orthographic camera down -Z: 200x100 pixels show x in [-4, 4], y in [-2, 2]
// (25 pixels per unit), and one light whose ambient term alone shows a colour:
// C = alpha_a C_l C_o with alpha_a = 1, C_l = 1 is C_o.
const char* kFlatScene = R"(
[camera]
projection = "orthographic"
position = [0, 0, 5]
target = [0, 0, 0]
ortho_height = 4
near = 1
far = 10
[background]
color = [0, 0, 0]
[output]
width = 200
height = 100
)";

// A quad of colour `rgb` at depth z (world), half-size `half`, centred at x.
// `head`: keys of the object itself (visible); `extra`: more of its tables.
std::string quad(const std::string& name, const std::string& rgb, float z, float half = 1.0f, float x = 0.0f,
                 const std::string& extra = "", const std::string& head = "") {
    return "\n[[objects]]\nname = \"" + name + "\"\n" + head + "[objects.mesh]\nsource = \"quad\"\n[objects.transform]\ntranslate = [" +
           std::to_string(x) + ", 0, " + std::to_string(z) + "]\nscale = [" + std::to_string(half) + ", " +
           std::to_string(half) + ", 1]\n[objects.material]\ncolor = " + rgb +
           "\nambient = 1\ndiffuse = 0\nspecular = 0\n" + extra;
}

// A scene with the ambient light (no diffuse, no specular) that shows C_o as is.
std::string scene(const std::string& objects, const std::string& more = "") {
    return std::string(kFlatScene) + more + "\n[[lights]]\nposition = [0, 0, 5]\n" + objects;
}

void expectColour(const Image& img, int x, int y, glm::vec3 want, const char* what) {
    ASSERT_FALSE(img.empty());
    glm::vec3 got = img.at(x, y);
    EXPECT_NEAR(got.x, want.x, kTolerance) << what << " at (" << x << "," << y << ")";
    EXPECT_NEAR(got.y, want.y, kTolerance) << what << " at (" << x << "," << y << ")";
    EXPECT_NEAR(got.z, want.z, kTolerance) << what << " at (" << x << "," << y << ")";
}

const glm::vec3 kRed(1, 0, 0), kGreen(0, 1, 0), kBlue(0, 0, 1), kBlack(0, 0, 0);

TEST(Objects, TheZBufferKeepsTheNearerSurfaceWhateverTheDrawOrder) {
    // The red quad is nearer (z = 1) but drawn first; the green one behind it (z = -1) second.
    Image img = render("occlusion", scene(quad("front", "[1, 0, 0]", 1.0f) + quad("back", "[0, 1, 0]", -1.0f, 1.5f)));
    expectColour(img, 100, 50, kRed, "the nearer quad");
    expectColour(img, 100 + 31, 50, kGreen, "the farther quad around it");  // x = 1.25: outside the red one
}

TEST(Objects, WithoutTheDepthTestTheDrawOrderDecides) {
    Image img = render("no_depth_test", scene(quad("front", "[1, 0, 0]", 1.0f) + quad("back", "[0, 1, 0]", -1.0f, 1.5f),
                                              "[depth]\ntest = false\n"));
    expectColour(img, 100, 50, kGreen, "the quad drawn last");
}

TEST(Objects, TheDepthFunctionIsGlDepthFunc) {
    // The buffer is cleared to 1 (far): "greater" passes nothing, "always" ignores depth, "lequal" is like less.
    const std::string two = quad("front", "[1, 0, 0]", 1.0f) + quad("back", "[0, 1, 0]", -1.0f, 1.5f);
    expectColour(render("func_greater", scene(two, "[depth]\nfunc = \"greater\"\n")), 100, 50, kBlack, "greater");
    expectColour(render("func_always", scene(two, "[depth]\nfunc = \"always\"\n")), 100, 50, kGreen, "always");
    expectColour(render("func_lequal", scene(two, "[depth]\nfunc = \"lequal\"\n")), 100, 50, kRed, "lequal");
    expectColour(render("func_never", scene(two, "[depth]\nfunc = \"never\"\n")), 100, 50, kBlack, "never");
    // Per object: the back quad alone with "always" is drawn over the nearer one.
    expectColour(render("func_object", scene(quad("front", "[1, 0, 0]", 1.0f) +
                                             quad("back", "[0, 1, 0]", -1.0f, 1.5f, 0.0f, "[objects.depth]\nfunc = \"always\"\n"))),
                 100, 50, kGreen, "an object's own depth function");
    // Without depth writes the nearer quad, drawn first, leaves nothing to stop the farther one.
    expectColour(render("no_depth_write", scene(two, "[depth]\nwrite = false\n")), 100, 50, kGreen, "write = false");
}

TEST(Objects, DepthBufferViewShowsOneMinusTheStoredDepth) {
    // A perspective camera at distance 4 from a quad facing it: z_eye = 4 at its centre.
    const float n = 0.5f, f = 20.0f, z = 4.0f;
    const std::string text = R"(
[camera]
position = [0, 0, 4]
near = 0.5
far = 20
[debug]
view = "depth_buffer"
[output]
width = 100
height = 100
[[lights]]
[mesh]
source = "quad"
)";
    Image img = render("depth_buffer", text);
    // z_ndc = (f + n) / (f - n) - 2 f n / ((f - n) z); d = (z_ndc + 1) / 2; grey = 1 - d.
    const float z_ndc = (f + n) / (f - n) - 2.0f * f * n / ((f - n) * z);
    const float grey = 1.0f - 0.5f * (z_ndc + 1.0f);
    expectColour(img, 50, 50, glm::vec3(grey), "1 - d");
    // The linear `depth` view of the same point: 1 - (z - near) / (far - near).
    Image linear = render("depth_linear", text, {"--set", "debug.view=depth"});
    expectColour(linear, 50, 50, glm::vec3(1.0f - (z - n) / (f - n)), "linear depth");
    EXPECT_GT(std::fabs(grey - (1.0f - (z - n) / (f - n))), 0.05f);  // the two differ: the lesson
}

TEST(Objects, InstancesAreCopiesOffsetBySpacingAroundTheObject) {
    const std::string text = scene(quad("row", "[0, 0, 1]", 0.0f, 0.25f, 0.5f,
                                        "[objects.instances]\ncount = [3, 1, 1]\nspacing = [1.5, 1, 1]\n"));
    Image img = render("instances", text);
    // Copies at x = 0.5 + (i - 1) * 1.5: -1, 0.5, 2  ->  pixels 75, 112.5, 150.
    for (int px : {75, 112, 150}) expectColour(img, px, 50, kBlue, "a copy");
    for (int px : {94, 131, 170}) expectColour(img, px, 50, kBlack, "between the copies");
    // A grid in y too: count [1, 2, 1] centres two copies at y = +-0.5 (pixels 37.5 and 62.5).
    Image grid = render("instances_y", scene(quad("col", "[0, 0, 1]", 0.0f, 0.2f, 0.0f,
                                                  "[objects.instances]\ncount = [1, 2, 1]\nspacing = [1, 1, 1]\n")));
    expectColour(grid, 100, 37, kBlue, "the upper copy");
    expectColour(grid, 100, 62, kBlue, "the lower copy");
    expectColour(grid, 100, 50, kBlack, "between them");
}

TEST(Objects, EachObjectHasItsOwnMaterialShadingAndVisibility) {
    const std::string objects = quad("left", "[1, 0, 0]", 0.0f, 0.8f, -2.0f) +
                                quad("right", "[0, 0, 1]", 0.0f, 0.8f, 2.0f, "[objects.shading]\ntoon_levels = 2\n") +
                                quad("hidden", "[0, 1, 0]", 0.5f, 3.0f, 0.0f, "", "visible = false\n");
    const std::string text = scene(objects);
    Image img = render("per_object", text, {"--set", "objects.right.material.color=[0, 0, 0.7]"});
    expectColour(img, 50, 50, kRed, "the left object's colour");
    // Toon levels 2 on the right object only: floor(0.7 * 2) / 2 = 0.5.
    expectColour(img, 150, 50, glm::vec3(0, 0, 0.5f), "the right object's toon shading");
    expectColour(img, 100, 50, kBlack, "the hidden object");
}

TEST(Objects, SetOfAnObjectKeyOnSeveralObjectsIsAnErrorSayingHowToAddressOne) {
    const std::string dir = scratchDir("objects_set");
    const std::string preset = writeFile(dir, "two.toml", scene(quad("a", "[1, 0, 0]", 0.0f) + quad("b", "[0, 1, 0]", 0.5f)));
    RunResult r = runPlayground({"--headless", "--preset", preset, "--out", dir + "/x.png", "--set", "material.color=[0,0,1]"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--set material.color: the scene has 2 objects: address one, e.g. objects.0.material.color"),
              std::string::npos)
        << r.err;
    r = runPlayground({"--headless", "--preset", preset, "--out", dir + "/x.png", "--set", "objects.c.material.ambient=1"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("no object is named \"c\""), std::string::npos) << r.err;
}

TEST(Objects, AMissingMeshOfOneObjectNamesItsKeyAndLine) {
    const std::string dir = scratchDir("objects_missing");
    const std::string preset = writeFile(dir, "m.toml", scene(quad("a", "[1, 0, 0]", 0.0f) +
                                                              "\n[[objects]]\n[objects.mesh]\nsource = \"nothere.obj\"\n"));
    RunResult r = runPlayground({"--headless", "--preset", preset, "--out", dir + "/x.png"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("objects.1.mesh.source: nothere.obj is neither a built-in"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("m.toml:"), std::string::npos) << r.err;
}

TEST(Objects, ASavedSceneRendersTheSamePixels) {
    const std::string dir = scratchDir("objects_save");
    const std::string text =
        scene(quad("front", "[1, 0, 0]", 1.0f, 0.7f, -1.0f, "[objects.shading]\nwireframe = true\n") +
                  quad("back", "[0, 1, 0]", -1.0f, 0.4f, 1.0f, "[objects.instances]\ncount = [2, 2, 1]\nspacing = [1, 1, 1]\n"),
              "[depth]\nfunc = \"lequal\"\n");
    const std::string preset = writeFile(dir, "orig.toml", text);
    fs::remove(dir + "/orig.png");
    RunResult saved = runPlayground({"--headless", "--preset", preset, "--save-preset", dir + "/saved.toml"});
    ASSERT_EQ(saved.exit_code, 0) << saved.err;
    EXPECT_FALSE(fs::exists(dir + "/orig.png"));  // without --out nothing is rendered
    ASSERT_EQ(runPlayground({"--headless", "--preset", preset, "--out", dir + "/orig.png"}).exit_code, 0);
    ASSERT_EQ(runPlayground({"--headless", "--preset", dir + "/saved.toml", "--out", dir + "/saved.png"}).exit_code, 0);
    Image a = loadPng(dir + "/orig.png"), b = loadPng(dir + "/saved.png");
    ASSERT_FALSE(a.empty());
    EXPECT_EQ(a.rgb, b.rgb);
    EXPECT_EQ(loadPresetFile(dir + "/saved.toml"), loadPresetFile(preset));
}

// A "tent" of two triangles sharing the edge (0,0,0)-(0,0,-2) (indices 1 and 2), seen from above,
// without normals in the file: by default (and with "smooth") the shared vertices get
// n = normalize(n_left + n_right), the others their own triangle's normal.
const char* kTentObj = R"(v -1 -0.5 0
v 0 0.5 0
v 0 0.5 -2
v 1 -0.5 0
f 1 2 3
f 2 4 3
)";

glm::vec3 normalColour(glm::vec3 n) { return 0.5f * glm::normalize(n) + 0.5f; }

TEST(Objects, MeshNormalsFollowTheCourseFormula) {
    const std::string dir = scratchDir("objects_normals");
    writeFile(dir, "tent.obj", kTentObj);
    auto tent = [&](const std::string& normals) {
        return "[camera]\nprojection = \"orthographic\"\nposition = [0, 5, -1]\ntarget = [0, 0, -1]\n"
               "up = [0, 0, -1]\northo_height = 3\n[debug]\nview = \"normals\"\n[output]\nwidth = 120\nheight = 120\n"
               "[shading]\ncull_backfaces = false\n[mesh]\nsource = \"tent.obj\"\nfit = false\n" +
               (normals.empty() ? std::string() : "normals = \"" + normals + "\"\n");
    };
    const glm::vec3 n_left = glm::normalize(glm::cross(glm::vec3(1, 1, 0), glm::vec3(1, 1, -2)));
    const glm::vec3 n_right = glm::normalize(glm::cross(glm::vec3(1, -1, 0), glm::vec3(0, 0, -2)));
    const glm::vec3 shared = glm::normalize(n_left + n_right);
    // The left triangle's centroid (x = -1/3, z = -2/3) is at pixel (40 - 13.3, 60 - 13.3) seen from above
    // with -Z up on screen: 40 px per unit, x to the right, -z upwards.
    const int cx = int(60 - 40.0f / 3.0f), cy = int(60 - 40.0f * (2.0f / 3.0f - 1.0f));
    // The interpolated normal at the centroid: the mean of its three vertex normals, normalized.
    const glm::vec3 at_centroid = (n_left + shared + shared) / 3.0f;
    for (const std::string& mode : {std::string(), std::string("smooth")}) {
        Image img = loadPng([&] {
            const std::string p = writeFile(dir, "tent_" + mode + ".toml", tent(mode));
            RunResult r = runPlayground({"--headless", "--preset", p, "--out", dir + "/tent_" + mode + ".png"});
            EXPECT_EQ(r.exit_code, 0) << r.err;
            return dir + "/tent_" + mode + ".png";
        }());
        glm::vec3 got = img.at(cx, cy), want = normalColour(at_centroid);
        EXPECT_NEAR(glm::length(got - want), 0.0f, 3.5f / 255.0f) << "normals = \"" << mode << "\"";
    }
    // "flat": every pixel of the left triangle shows its face normal.
    const std::string p = writeFile(dir, "tent_flat.toml", tent("flat"));
    ASSERT_EQ(runPlayground({"--headless", "--preset", p, "--out", dir + "/tent_flat.png"}).exit_code, 0);
    glm::vec3 got = loadPng(dir + "/tent_flat.png").at(cx, cy);
    EXPECT_NEAR(glm::length(got - normalColour(n_left)), 0.0f, 3.5f / 255.0f);
}

// Every shipped preset, rewritten with its one object under [[objects]] (named,
// so the writer keeps the form), renders the same pixels as the preset itself.
TEST(Objects, EveryShippedPresetRendersTheSameAsOneObjectUnderObjects) {
    const std::string dir = scratchDir("objects_form");
    // The rewritten presets go to the test's own folder, never beside the shipped ones (where a test
    // listing presets/ at the same time would find them); the one folder presets name relative to
    // themselves, custom/, is linked in so that their paths resolve the same.
    std::error_code ec;
    fs::create_directory_symlink(fs::path(SP_SOURCE_DIR) / "presets" / "custom", fs::path(dir) / "custom", ec);
    int n = 0;
    for (const auto& entry : fs::directory_iterator(fs::path(SP_SOURCE_DIR) / "presets")) {
        if (entry.path().extension() != ".toml") continue;
        SCOPED_TRACE(entry.path().string());
        Scene s = loadPresetFile(entry.path().string());
        if (!savesAsTopLevelObject(s)) continue;  // already written with [[objects]]
        s.objects[0].name = "the_object";
        const std::string as_objects = dir + "/" + entry.path().stem().string() + ".objects-test.toml";
        savePresetFile(s, as_objects);
        ASSERT_NE(readText(as_objects).find("[[objects]]"), std::string::npos);
        const std::string a = dir + "/" + entry.path().stem().string() + ".png", b = dir + "/" + entry.path().stem().string() + ".objects.png";
        RunResult ra = runPlayground({"--headless", "--preset", entry.path().string(), "--out", a, "--width", "64", "--height", "36"});
        RunResult rb = runPlayground({"--headless", "--preset", as_objects, "--out", b, "--width", "64", "--height", "36"});
        fs::remove(as_objects);
        ASSERT_EQ(ra.exit_code, 0) << ra.err;
        ASSERT_EQ(rb.exit_code, 0) << rb.err;
        EXPECT_EQ(loadPng(a).rgb, loadPng(b).rgb);
        ++n;
    }
    EXPECT_GE(n, 48);
}

}  // namespace
}  // namespace sp::test
