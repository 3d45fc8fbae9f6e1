// Hostile input against the headless program: each case of issue #9's table,
// with inputs made here (big or special files are generated, not committed).
// The bar for every one: exit 0, 1 or 2 (never a signal), no hang past the
// documented limits, peak RSS under 600 MB with no ulimit, and a message that
// names the preset file, line and key or the file refused and why.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "test_support.h"

namespace sp::test {
namespace {

namespace fs = std::filesystem;

constexpr long kRssLimitKb = 600 * 1024;
const char* kModels = "/usr/share/assimp/models";

std::string firstLine(const std::string& s) { return s.substr(0, s.find('\n')); }

// The bar every hostile run must clear.
void expectSurvived(const MeasuredRun& r, const std::string& what) {
    EXPECT_FALSE(r.killed) << what << ": still running at the limit";
    EXPECT_FALSE(r.signalled) << what << ": ended by a signal, exit " << r.exit_code << "\n" << r.err;
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1 || r.exit_code == 2) << what << ": exit " << r.exit_code;
    EXPECT_LT(r.peak_rss_kb, kRssLimitKb) << what;
}

struct Scratch {
    std::string dir;
    explicit Scratch(const std::string& name) : dir(scratchDir("hostile_" + name)) {}
    std::string preset(const std::string& name, const std::string& text) { return writeFile(dir, name, text); }
    MeasuredRun render(const std::string& preset_path, std::vector<std::string> extra = {}, double timeout = 60) {
        std::vector<std::string> args = {"--headless", "--preset", preset_path, "--out", dir + "/out.png",
                                         "--width", "64", "--height", "64"};
        args.insert(args.end(), extra.begin(), extra.end());
        return runPlaygroundMeasured(args, timeout);
    }
};

// ImGui indexes a draw list with 16 bits: a label of ~17,000 glyphs used to abort (SIGABRT on
// `_VtxCurrentIdx < (1<<16)`). A --split or [compare] value of tens of thousands of characters is cut
// (ui/shown_text.h), drawn, and says how much was left out.
TEST(HostileInput, LabelsOfTensOfThousandsOfGlyphsAreCutNotAnAbort) {
    const std::string dir = scratchDir("hostile/long_text");
    const std::string preset = writeFile(dir, "p.toml", "[mesh]\nsource = \"cube\"\n[output]\nwidth = 160\nheight = 90\n");
    const std::string long_title = std::string(30000, 'x');
    MeasuredRun split = runPlaygroundMeasured({"--headless", "--preset", preset, "--split", "title=\"" + long_title + "\"",
                                               "--out", dir + "/split.png"},
                                              60);
    EXPECT_EQ(split.exit_code, 0) << split.err;
    EXPECT_FALSE(split.signalled) << split.err;
    const std::string compare = writeFile(dir, "c.toml", "title = \"" + std::string(20000, 'T') + "\"\n[mesh]\nsource = \"cube\"\n"
                                                         "[output]\nwidth = 160\nheight = 90\n[compare]\nright = { title = \"" +
                                                         std::string(20000, 'y') + "\" }\n");
    MeasuredRun cmp = runPlaygroundMeasured({"--headless", "--preset", compare, "--out", dir + "/compare.png"}, 60);
    EXPECT_EQ(cmp.exit_code, 0) << cmp.err;
    EXPECT_FALSE(cmp.signalled) << cmp.err;
}

// Files a model names stay in its folder (after `..` and links), as includes do: a glTF buffer at
// "../../../../etc/passwd" is not read (its bytes used to reach --mesh-info's fit.centre), and an MTL's
// map_Kd outside the folder is not loaded.
TEST(HostileInput, AModelsFilesStayInItsFolder) {
    const std::string dir = scratchDir("hostile/model_folder");
    const std::string deep = dir + "/models/deep";
    fs::create_directories(deep);
    writeFile(dir, "secret.png", "not even an image, and not the model's");
    writeFile(deep, "evil.gltf",
              "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"uri\":\"../../../../../../../../../etc/passwd\",\"byteLength\":36}],"
              "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":36}],\"accessors\":[{\"bufferView\":0,"
              "\"componentType\":5126,\"count\":3,\"type\":\"VEC3\",\"min\":[-1e9,-1e9,-1e9],\"max\":[1e9,1e9,1e9]}],"
              "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}}]}],\"nodes\":[{\"mesh\":0}],"
              "\"scenes\":[{\"nodes\":[0]}],\"scene\":0}");
    const std::string gltf = writeFile(deep, "g.toml", "[mesh]\nsource = \"evil.gltf\"\n");
    MeasuredRun r = runPlaygroundMeasured({"--headless", "--preset", gltf, "--mesh-info"}, 60);
    EXPECT_EQ(r.exit_code, 2) << r.err << r.out;
    EXPECT_NE(r.err.find("outside the model's folder"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("fit"), std::string::npos) << r.out;
    writeFile(deep, "b.obj", "mtllib b.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl mat\nf 1/1 2/2 3/3\n");
    for (const std::string& map : {std::string("../../secret.png"), dir + "/secret.png"}) {
        writeFile(deep, "b.mtl", "newmtl mat\nKd 1 1 1\nmap_Kd " + map + "\n");
        const std::string obj = writeFile(deep, "b.toml", "[mesh]\nsource = \"b.obj\"\n");
        MeasuredRun m = runPlaygroundMeasured({"--headless", "--preset", obj, "--out", dir + "/b.png"}, 60);
        EXPECT_EQ(m.exit_code, 0) << m.err;
        EXPECT_NE(m.err.find("drawing the checker pattern"), std::string::npos) << map << ": " << m.err;
        EXPECT_EQ(m.err.find(dir + "/secret.png"), std::string::npos) << map << ": the file outside is not read: " << m.err;
    }
}

TEST(HostileInput, BrokenRawModelsWithNullChildrenDoNotCrash) {
    Scratch s("raw");
    for (const char* f : {"RAW/WithColor.raw", "RAW/WithTexture.raw"}) {
        const std::string model = std::string(kModels) + "/" + f;
        if (!fs::exists(model)) GTEST_SKIP() << "assimp-testmodels missing";
        MeasuredRun r = s.render(s.preset("raw.toml", "[mesh]\nsource = \"" + model + "\"\n"));
        expectSurvived(r, f);
        EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2) << f << "\n" << r.err;
    }
}

TEST(HostileInput, OutOfMemoryModelIsRefusedFastWithoutUlimit) {
    Scratch s("oom");
    const std::string model = std::string(kModels) + "/invalid/OutOfMemory.off";
    if (!fs::exists(model)) GTEST_SKIP() << "assimp-testmodels missing";
    MeasuredRun r = s.render(s.preset("oom.toml", "[mesh]\nsource = \"" + model + "\"\n"));
    expectSurvived(r, "OutOfMemory.off");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_LT(r.seconds, 5.0);
    EXPECT_NE(r.err.find("oom.toml:2:10: mesh.source: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--model-memory-limit"), std::string::npos) << r.err;
}

TEST(HostileInput, ModelMemoryAndTimeLimitsAreTheUsers) {
    Scratch s("model_limits");
    const std::string model = sourceDir() + "/assets/models/cube_with_normals.obj";
    const std::string preset = s.preset("cube.toml", "[mesh]\nsource = \"" + model + "\"\n");
    EXPECT_EQ(s.render(preset, {"--model-memory-limit", "64M", "--model-time-limit", "10"}).exit_code, 0);
    MeasuredRun bad = s.render(preset, {"--model-memory-limit", "lots"});
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_NE(bad.err.find("--model-memory-limit"), std::string::npos) << bad.err;
}

TEST(HostileInput, SpecialFilesAsPresetAreRefused) {
    Scratch s("special_preset");
    const std::string fifo = s.dir + "/fifo.toml";
    ::unlink(fifo.c_str());
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    fs::create_directories(s.dir + "/folder.toml");
    const std::pair<std::string, std::string> cases[] = {
        {"/dev/zero", "is a device"}, {"/dev/urandom", "is a device"}, {fifo, "FIFO"}, {s.dir + "/folder.toml", "folder"}};
    for (const auto& [path, why] : cases) {
        MeasuredRun r = s.render(path, {}, 20);
        expectSurvived(r, path);
        EXPECT_EQ(r.exit_code, 2) << path;
        EXPECT_EQ(r.err.rfind(path + ": ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
    }
    // Over the 1 MiB cap: refused with the sizes, not parsed.
    std::string big = s.dir + "/big.toml";
    std::ofstream(big) << "title = \"" << std::string(1100000, 'x') << "\"\n";
    MeasuredRun r = s.render(big);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("the limit for this kind of file is 1 MiB"), std::string::npos) << r.err;
}

// A custom shader whose fragment file is `fragment`, next to a plain vertex shader.
std::string customPreset(Scratch& s, const std::string& name, const std::string& fragment) {
    return s.preset(name + ".toml", "[shading]\nmodel = \"custom\"\nvertex = \"" + sourceDir() +
                                        "/presets/custom/wave.vert\"\nfragment = \"" + fragment + "\"\n");
}

const char* kFragmentHead = "#version 330 core\nout vec4 FragColor;\n";

TEST(HostileInput, SpecialFilesAsShadersAndIncludesAreRefused) {
    Scratch s("special_shader");
    MeasuredRun r = s.render(customPreset(s, "urandom", "/dev/urandom"), {}, 20);
    expectSurvived(r, "/dev/urandom as shader");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("is a device"), std::string::npos) << r.err;

    fs::create_directories(s.dir + "/inc_dir");
    for (const std::string& inc : {std::string("/dev/zero"), s.dir + "/inc_dir"}) {
        writeFile(s.dir, "inc.frag", std::string(kFragmentHead) + "#include \"" + inc + "\"\nvoid main() { FragColor = vec4(1); }\n");
        r = s.render(customPreset(s, "inc", s.dir + "/inc.frag"), {}, 20);
        expectSurvived(r, inc);
        EXPECT_EQ(r.exit_code, 2) << inc;
        EXPECT_NE(r.err.find(s.dir + "/inc.frag:3: "), std::string::npos) << r.err;
    }
}

TEST(HostileInput, IncludesOutsideTheAllowedFoldersAreRefusedWithoutQuotingThem) {
    Scratch s("include_outside");
    for (const std::string& inc : {std::string("/etc/passwd"), std::string("../../../../../../../../etc/passwd")}) {
        writeFile(s.dir, "out.frag", std::string(kFragmentHead) + "#include \"" + inc + "\"\nvoid main() { FragColor = vec4(1); }\n");
        MeasuredRun r = s.render(customPreset(s, "out", s.dir + "/out.frag"));
        expectSurvived(r, inc);
        EXPECT_EQ(r.exit_code, 2);
        EXPECT_NE(r.err.find(s.dir + "/out.frag:3: include outside the allowed folders"), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find("root:"), std::string::npos) << "a line of /etc/passwd was echoed: " << r.err;
    }
    // The shader folder stays allowed, as the shipped custom preset shows.
    EXPECT_EQ(s.render(sourceDir() + "/presets/custom_shader.toml").exit_code, 0);
}

TEST(HostileInput, HugeGlslLinesCostLinearTimeNotStack) {
    Scratch s("long_lines");
    const std::string body = "void main() { FragColor = vec4(1); }\n";
    const std::pair<std::string, std::string> cases[] = {
        {"spaces", std::string(40000, ' ') + "\n"},
        {"identifier", "float " + std::string(100000, 'a') + ";\n"},
        {"annotation", "uniform float k; // ui: " + std::string(100000, '7') + " 1 2\n"},
        {"annotation_spaces", "uniform float k; //" + std::string(60000, ' ') + "ui:" + std::string(60000, ' ') + "\n"},
        {"include", "#include \"" + std::string(100000, 'a') + "\"\n"},
        {"directive", "#" + std::string(100000, ' ') + "include\n"},
    };
    for (const auto& [name, line] : cases) {
        writeFile(s.dir, name + ".frag", std::string(kFragmentHead) + line + body);
        MeasuredRun r = s.render(customPreset(s, name, s.dir + "/" + name + ".frag"));
        expectSurvived(r, name);
        EXPECT_LT(r.seconds, 20.0) << name;
    }
}

TEST(HostileInput, OutputMustBeARegularFile) {
    Scratch s("out_special");
    const std::string preset = s.preset("ok.toml", "[mesh]\nsource = \"cube\"\n");
    const std::string fifo = s.dir + "/fifo.png";
    ::unlink(fifo.c_str());
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    fs::create_directories(s.dir + "/folder.png");
    const std::string device = s.dir + "/device.png";
    fs::remove(device);
    fs::create_symlink("/dev/null", device);
    const std::pair<std::string, std::string> refused[] = {
        {fifo, "FIFO"},
        {s.dir + "/folder.png", "folder"},
        {s.dir + "/no/such/folder/x.png", "does not exist"},
        {device, "device"},
        // Not a PNG's name: refused before anything is rendered (only PNG is written).
        {"/dev/null", "must end in .png"},
    };
    for (const auto& [out, why] : refused) {
        MeasuredRun r = runPlaygroundMeasured({"--headless", "--preset", preset, "--out", out, "--width", "16", "--height", "16"}, 20);
        expectSurvived(r, out);
        EXPECT_EQ(r.exit_code, 2) << out;
        EXPECT_NE(r.err.find("--out " + out + ": "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
    }
    struct stat st {};
    ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the FIFO was replaced";

    // A symlink to a regular file is followed: the link stays, its target gets the PNG.
    const std::string target = s.dir + "/target.png", link = s.dir + "/link.png";
    writeFile(s.dir, "target.png", "old");
    fs::remove(link);
    fs::create_symlink(target, link);
    MeasuredRun r = runPlaygroundMeasured({"--headless", "--preset", preset, "--out", link, "--width", "16", "--height", "16"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(loadPng(target).width, 16);
    // A dangling one is refused.
    fs::remove(link);
    fs::create_symlink(s.dir + "/missing.png", link);
    r = runPlaygroundMeasured({"--headless", "--preset", preset, "--out", link});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_FALSE(fs::exists(s.dir + "/missing.png"));
}

TEST(HostileInput, SavePresetWritesTheLoadedSceneToRegularFilesOnly) {
    Scratch s("save_preset");
    const std::string preset = s.preset("in.toml", "[mesh]\nsource = \"torus\"\n");
    const std::string saved = s.dir + "/saved.toml";
    fs::remove(s.dir + "/out.png");
    MeasuredRun r = runPlaygroundMeasured({"--headless", "--preset", preset, "--set", "fog.enabled=true", "--save-preset", saved});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_FALSE(fs::exists(s.dir + "/out.png"));
    const std::string text = readText(saved);
    EXPECT_NE(text.find("source = 'torus'"), std::string::npos) << text;
    // What was written loads back and renders.
    EXPECT_EQ(s.render(saved).exit_code, 0);
    const std::string fifo = s.dir + "/fifo.toml";
    ::unlink(fifo.c_str());
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    r = runPlaygroundMeasured({"--headless", "--preset", preset, "--save-preset", fifo}, 20);
    expectSurvived(r, "--save-preset FIFO");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--save-preset " + fifo + ": is a FIFO"), std::string::npos) << r.err;
}

TEST(HostileInput, StaleTemporariesOfAKilledSaveAreRemovedOnTheNextStart) {
    Scratch s("stale_tmp");
    const std::string preset = s.preset("ok.toml", "[mesh]\nsource = \"cube\"\n");
    const std::string old_tmp = writeFile(s.dir, ".out.png.tmp-AbC123", "half");
    const std::string new_tmp = writeFile(s.dir, ".other.png.tmp-XyZ789", "in progress");
    fs::last_write_time(old_tmp, fs::file_time_type::clock::now() - std::chrono::minutes(5));
    EXPECT_EQ(s.render(preset).exit_code, 0);
    EXPECT_FALSE(fs::exists(old_tmp)) << "a temporary older than a minute stays";
    EXPECT_TRUE(fs::exists(new_tmp)) << "a fresh temporary (a save in progress elsewhere) was removed";
}

TEST(HostileInput, ImageHeaderClaimingHugeSizeNamesTheLimit) {
    Scratch s("huge_png");
    // A PNG signature and an IHDR chunk claiming 100000 x 100000, then nothing.
    std::string png = "\x89PNG\r\n\x1a\n";
    png += std::string("\0\0\0\x0dIHDR", 8);
    png += std::string("\x00\x01\x86\xa0\x00\x01\x86\xa0\x08\x02\x00\x00\x00", 13);
    png += std::string("\0\0\0\0", 4);
    writeFile(s.dir, "huge.png", png);
    MeasuredRun r = s.render(s.preset("huge.toml", "[texture]\ndiffuse = \"huge.png\"\n"));
    expectSurvived(r, "huge.png");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("huge.toml:2:11: texture.diffuse: " + s.dir + "/huge.png: image is 100000x100000; the limit is"),
              std::string::npos)
        << r.err;
}

TEST(HostileInput, AssetErrorsNameThePresetLineColumnAndKey) {
    Scratch s("asset_where");
    MeasuredRun r = s.render(s.preset("mesh.toml", "title = \"x\"\n[mesh]\nsource = \"sphese\"\n"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(firstLine(r.err).rfind(s.dir + "/mesh.toml:3:10: mesh.source: sphese is neither a built-in", 0), 0u) << r.err;

    r = s.render(s.preset("tex.toml", "[texture]\n\nnormal = \"nope.png\"\n"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(firstLine(r.err).rfind(s.dir + "/tex.toml:3:10: texture.normal: nope.png is neither", 0), 0u) << r.err;

    fs::create_directories(s.dir + "/sky");
    r = s.render(s.preset("sky.toml", "[skybox]\nsource = \"sky\"\n"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(firstLine(r.err).rfind(s.dir + "/sky.toml:2:10: skybox.source: " + s.dir + "/sky: no px.* image", 0), 0u)
        << r.err;

    // Given by --set: named as the override.
    r = s.render(s.preset("ok.toml", ""), {"--set", "mesh.source=\"nothing.obj\""});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(firstLine(r.err).rfind("--set mesh.source: nothing.obj is neither", 0), 0u) << r.err;
}

TEST(HostileInput, RelativePathsResolveAgainstThePresetsFolderHoweverItIsNamed) {
    Scratch s("relative");
    fs::copy_file(sourceDir() + "/assets/models/cube_with_normals.obj", s.dir + "/cube.obj",
                  fs::copy_options::overwrite_existing);
    s.preset("rel.toml", "[mesh]\nsource = \"cube.obj\"\n");
    fs::create_directories(s.dir + "/sub");
    for (const auto& [cwd, name] : std::vector<std::pair<std::string, std::string>>{
             {s.dir, "rel.toml"}, {s.dir, "./rel.toml"}, {s.dir + "/sub", "../rel.toml"}}) {
        MeasuredRun r = runPlaygroundMeasured({"--headless", "--preset", name, "--out", s.dir + "/rel.png"}, 60, cwd);
        EXPECT_EQ(r.exit_code, 0) << cwd << " " << name << ": " << r.err;
    }
}

TEST(HostileInput, OutputSizeIsBudgetedBeforeAllocating) {
    Scratch s("output_budget");
    const std::string preset = s.preset("ok.toml", "");
    MeasuredRun r = runPlaygroundMeasured(
        {"--headless", "--preset", preset, "--out", s.dir + "/big.png", "--width", "16384", "--height", "16384"}, 20);
    expectSurvived(r, "16384x16384");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_LT(r.seconds, 5.0);
    EXPECT_NE(r.err.find("--width 16384: wider than the output limit of 8192"), std::string::npos) << r.err;

    r = runPlaygroundMeasured({"--headless", "--preset", s.preset("msaa.toml", "[output]\nwidth = 4096\nheight = 4096\nmsaa = 4\n"),
                               "--out", s.dir + "/msaa.png"}, 20);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("67108864 samples; the limit is 16777216 (--max-output-samples raises it)"), std::string::npos)
        << r.err;
}

TEST(HostileInput, RunawayShaderEndsAtTheTimeout) {
    Scratch s("runaway");
    // llvmpipe ends a bare `while (true) {}` after about 65,535 iterations, and drops a loop whose
    // result it can fold; 64 dependent statements and an exit that never comes run for about 20 s.
    std::string loop = "float x = gl_FragCoord.x;\nwhile (true) {\n";
    for (int i = 0; i < 64; ++i) loop += "  x = fract(x * 1." + std::to_string(10 + i) + " + 0.1);\n";
    loop += "  if (x > 2.0) break;\n}\n";
    writeFile(s.dir, "loop.frag", std::string(kFragmentHead) + "void main() {\n" + loop + "FragColor = vec4(x);\n}\n");
    MeasuredRun r = s.render(customPreset(s, "loop", s.dir + "/loop.frag"), {"--timeout", "3"}, 30);
    expectSurvived(r, "while (true)");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_LT(r.seconds, 10.0);
    EXPECT_NE(r.err.find("render timed out after 3 s (a shader may loop forever)"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sp::test

// Every file of assimp-testmodels (valid and broken, every format), as mesh.source: loaded or refused
// with a message naming the preset key, never a signal, a hang or 600 MB. One test per folder, so that
// CTest spreads them over the cores; bench/hostile_sweep.sh reports the same run's figures.
namespace sp::test {
namespace {

std::vector<std::string> modelFolders() {
    std::vector<std::string> out;
    std::error_code ec;
    for (auto& e : fs::directory_iterator(kModels, ec))
        if (e.is_directory()) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    if (out.empty()) out.push_back("none");  // assimp-testmodels missing: the test says so
    return out;
}

class EveryTestModel : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryTestModel, IsLoadedOrRefusedCleanly) {
    const std::string folder = std::string(kModels) + "/" + GetParam();
    ASSERT_TRUE(fs::is_directory(folder)) << "assimp-testmodels missing (scripts/setup.sh installs it)";
    Scratch s("models_" + GetParam());
    std::vector<std::string> files;
    for (auto& e : fs::recursive_directory_iterator(folder))
        if (e.is_regular_file()) files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    for (const std::string& f : files) {
        std::string escaped;
        for (char c : f) escaped += (c == '\\' || c == '"') ? std::string("\\") + c : std::string(1, c);
        MeasuredRun r = s.render(s.preset("model.toml", "[mesh]\nsource = \"" + escaped + "\"\n"), {}, 60);
        expectSurvived(r, f);
        EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2) << f << ": exit " << r.exit_code << "\n" << r.err;
        if (r.exit_code == 2) {
            EXPECT_EQ(firstLine(r.err).rfind(s.dir + "/model.toml:2:10: mesh.source: ", 0), 0u) << f << ": " << r.err;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(AssimpTestModels, EveryTestModel, ::testing::ValuesIn(modelFolders()),
                         [](const auto& info) {
                             std::string n;
                             for (char c : info.param) n += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                             return n;
                         });

}  // namespace
}  // namespace sp::test

namespace sp::test {
namespace {

// The program's stb_image is Debian's libstb, not the copy inside assimp's libdraco (which allocated
// 1.8 GB for a PNG chunk that claims it: tests/fuzz/corpus/image/finding-png-idat-claims-1.8GB.png).
TEST(HostileInput, EveryStbImageCallBindsToDebiansLibstb) {
    Scratch s("stb_binding");
    const std::string preset = s.preset("tex.toml", "[texture]\ndiffuse = \"" + sourceDir() +
                                                        "/tests/fuzz/corpus/image/tiny.png\"\n");
    MeasuredRun r = runPlaygroundMeasured({"--headless", "--preset", preset, "--out", s.dir + "/out.png", "--width", "16",
                                           "--height", "16"},
                                          60, "", "LD_DEBUG=bindings");
    ASSERT_EQ(r.exit_code, 0) << r.err.substr(r.err.size() > 2000 ? r.err.size() - 2000 : 0);
    int stb_bindings = 0;
    std::istringstream lines(r.err);
    for (std::string line; std::getline(lines, line);) {
        if (line.find("symbol `stbi_") == std::string::npos) continue;
        ++stb_bindings;
        const size_t to = line.find(" to ");
        ASSERT_NE(to, std::string::npos) << line;
        EXPECT_NE(line.find("/libstb.so", to), std::string::npos) << line;
    }
    EXPECT_GT(stb_bindings, 0);
}

}  // namespace
}  // namespace sp::test
