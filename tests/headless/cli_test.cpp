// The command line: exit codes, one-line messages naming file, line and key.
#include <filesystem>
#include <sys/wait.h>

#include <gtest/gtest.h>

#include "test_support.h"

namespace sp::test {
namespace {

struct Case {
    std::string dir = scratchDir("cli");
    RunResult run(const std::string& name, const std::string& preset, std::vector<std::string> extra = {}) {
        std::string path = writeFile(dir, name + ".toml", preset);
        std::vector<std::string> args = {"--headless", "--preset", path, "--out", dir + "/" + name + ".png"};
        args.insert(args.end(), extra.begin(), extra.end());
        return runPlayground(args);
    }
};

std::string firstLine(const std::string& s) { return s.substr(0, s.find('\n')); }

TEST(Cli, RendersWithoutAnyDisplay) {
    Case c;
    RunResult r = c.run("ok", "[output]\nwidth = 64\nheight = 48\n");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    Image img = loadPng(c.dir + "/ok.png");
    EXPECT_EQ(img.width, 64);
    EXPECT_EQ(img.height, 48);
}

TEST(Cli, WidthHeightAndFramesOptions) {
    Case c;
    RunResult r = c.run("size", "", {"--width", "90", "--height", "30", "--frames", "4"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    Image img = loadPng(c.dir + "/size.png");
    EXPECT_EQ(img.width, 90);
    EXPECT_EQ(img.height, 30);
}

TEST(Cli, BadPresetExitsTwoWithFileLineColumnAndKey) {
    Case c;
    RunResult r = c.run("unknown", "[fog]\nenabled = true\ndensty = 2\n", {"--width", "32", "--height", "32"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(firstLine(r.err), c.dir + "/unknown.toml:3:1: fog.densty: unknown key");
    EXPECT_FALSE(std::filesystem::exists(c.dir + "/unknown.png"));

    r = c.run("range", "[material]\nambient = nan\n");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("range.toml:2:11: material.ambient: must be a finite number"), std::string::npos) << r.err;

    r = c.run("syntax", "[camera\nfov_y = 3\n");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("syntax.toml:1:"), std::string::npos) << r.err;

    r = c.run("type", "[shading]\nmodel = 3\n");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("type.toml:2:9: shading.model: expected one of"), std::string::npos) << r.err;
}

TEST(Cli, SetOverridesAndItsErrors) {
    Case c;
    RunResult r = c.run("set_ok", "", {"--width", "32", "--height", "32", "--set", "shading.model=gouraud", "--set",
                                       "lights.0.position=[1,2,3]", "--set", "fog.enabled=true"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    r = c.run("set_bad", "", {"--set", "material.shininess=-1"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(firstLine(r.err).rfind("--set material.shininess: ", 0), 0u) << r.err;
    r = c.run("set_noeq", "", {"--set", "material.shininess"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(firstLine(r.err).rfind("--set material.shininess: ", 0), 0u) << r.err;
}

TEST(Cli, SetChangesTheImage) {
    Case c;
    std::vector<std::string> size = {"--width", "80", "--height", "60"};
    ASSERT_EQ(c.run("base", "", size).exit_code, 0);
    auto with = size;
    with.insert(with.end(), {"--set", "material.color=[0.1,0.9,0.1]"});
    ASSERT_EQ(c.run("green", "", with).exit_code, 0);
    Image a = loadPng(c.dir + "/base.png"), b = loadPng(c.dir + "/green.png");
    EXPECT_GT(b.at(40, 30).g, a.at(40, 30).g + 0.2f);
}

TEST(Cli, MissingPresetAndBadArgumentsExitTwo) {
    EXPECT_EQ(runPlayground({"--headless", "--preset", "/nonexistent.toml", "--out", "/tmp/x.png"}).exit_code, 2);
    EXPECT_EQ(runPlayground({"--headless"}).exit_code, 2);
    EXPECT_EQ(runPlayground({"--headless", "--preset", "a.toml"}).exit_code, 2);
    EXPECT_EQ(runPlayground({"--headless", "--bogus"}).exit_code, 2);
    EXPECT_EQ(runPlayground({"--headless", "--preset", "a.toml", "--out", "b.png", "--width", "0"}).exit_code, 2);
    EXPECT_EQ(runPlayground({"--help"}).exit_code, 0);
}

TEST(Cli, MissingMeshFileExitsTwoNamingIt) {
    Case c;
    RunResult r = c.run("nomesh", "[mesh]\nsource = \"no_such_model.obj\"\n");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("no_such_model.obj"), std::string::npos) << r.err;
}

TEST(Cli, BrokenShaderExitsTwoWithFileAndLine) {
    Case c;
    // A copy of the shaders with a mistake in the shared lighting file.
    std::string shaders = c.dir + "/broken_shaders";
    std::filesystem::remove_all(shaders);
    std::filesystem::copy(sourceDir() + "/shaders", shaders);
    std::string lighting = readText(shaders + "/lighting.glsl");
    size_t at = lighting.find("vec3 u_v = normalize");
    ASSERT_NE(at, std::string::npos);
    lighting.insert(at, "vec3 oops = undefined_name;\n    ");
    writeFile(shaders, "lighting.glsl", lighting);
    int line = 1;
    for (size_t i = 0; i < at; ++i) line += lighting[i] == '\n';
    RunResult r = c.run("broken", "", {"--shader-dir", shaders});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(shaders + "/lighting.glsl:" + std::to_string(line) + ":"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("undefined_name"), std::string::npos) << r.err;
}

// No display is the machine's fault, not the user's: exit 1, as --help and docs/testing.md say.
TEST(Cli, WindowWithoutADisplayExitsOneSuggestingHeadless) {
    RunResult r = runPlayground({"--preset", sourceDir() + "/presets/default.toml"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("no display"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--headless"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
}

TEST(Cli, NoEglDriverExitsOne) {
    // glvnd finds no EGL vendor: the environment, not the input, is at fault.
    std::string cmd = "env -u DISPLAY __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json " + playgroundBin() +
                      " --headless --preset " + sourceDir() + "/presets/default.toml --out " + scratchDir("no_egl") + "/x.png 2>/dev/null";
    int status = std::system(cmd.c_str());
    EXPECT_EQ(WEXITSTATUS(status), 1);
}

TEST(Cli, AllRendersEveryPresetWithProgress) {
    Case c;
    std::string in = scratchDir("cli_all_in"), out = c.dir + "/all_out";
    std::filesystem::remove(in + "/c.toml");  // from an earlier run
    writeFile(in, "a.toml", "[output]\nwidth = 32\nheight = 32\n");
    writeFile(in, "b.toml", "[output]\nwidth = 32\nheight = 32\n[shading]\nmodel = \"flat\"\n");
    RunResult r = runPlayground({"--headless", "--all", in, "--out-dir", out});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("[1/2]"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("[2/2]"), std::string::npos) << r.out;
    EXPECT_TRUE(std::filesystem::exists(out + "/a.png"));
    EXPECT_TRUE(std::filesystem::exists(out + "/b.png"));
    // One bad preset: the others still render, the exit code says 2.
    writeFile(in, "c.toml", "[output]\nwidth = -1\n");
    r = runPlayground({"--headless", "--all", in, "--out-dir", out});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("c.toml:2:9: output.width"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sp::test
