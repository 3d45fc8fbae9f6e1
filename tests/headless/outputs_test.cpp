// Outputs never overwrite inputs (issue #23): every output flag against every input of the run, spelt
// as the same path, through `./` and `..`, a symbolic link and a hard link; refused with exit 2 before
// anything is written, except --update-references. And every write to stdout is checked.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "test_support.h"
#include "tool_dir.h"

namespace sp::test {
namespace {

namespace fs = std::filesystem;

const char* kCube = "[mesh]\nsource = \"cube\"\n[output]\nwidth = 32\nheight = 24\n";

struct RunFolder : ToolDir {
    explicit RunFolder(const std::string& name) : ToolDir("outputs/" + name) {
        preset("a.toml", kCube);
        EXPECT_EQ(runPlayground({"--headless", "--preset", path("a.toml"), "--out", path("ref.png")}).exit_code, 0);
        fs::create_directories(path("refs"));
        fs::copy_file(path("ref.png"), path("refs/a.png"));
        fs::create_directories(path("sub"));
    }
    // Runs in this folder; the files that must not change are compared before and after.
    MeasuredRun inHere(const std::vector<std::string>& args) { return runPlaygroundMeasured(args, 60, dir); }
};

void expectRefused(const MeasuredRun& r, const std::string& option) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(option), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("an output never overwrites an input"), std::string::npos) << r.err;
}

TEST(OutputsNeverInputs, EveryOutputFlagAgainstTheReference) {
    RunFolder t("reference");
    const std::string before = readText(t.path("ref.png"));
    fs::create_symlink("ref.png", t.path("link.png"));
    ASSERT_EQ(::link(t.path("ref.png").c_str(), t.path("hard.png").c_str()), 0);
    for (const char* same : {"ref.png", "./ref.png", "sub/../ref.png", "link.png", "hard.png"}) {
        expectRefused(t.inHere({"--headless", "--preset", "a.toml", "--out", same, "--compare", "ref.png"}), std::string("--out ") + same);
        expectRefused(t.inHere({"--headless", "--preset", "a.toml", "--out", "x.png", "--diff", same, "--compare", "ref.png"}),
                      std::string("--diff ") + same);
    }
    expectRefused(t.inHere({"--headless", "--preset", "a.toml", "--out-dir", "refs", "--compare-dir", "refs"}), "--out");
    expectRefused(t.inHere({"--headless", "--preset", "a.toml", "--out-dir", "out", "--diff", "refs", "--compare-dir", "refs"}),
                  "--diff");
    expectRefused(t.inHere({"--headless", "--preset", "a.toml", "--out", "x.png", "--compare", "ref.png", "--report",
                            "ref.png.json", "--save-preset", "ref.png"}),
                  "--save-preset ref.png");
    EXPECT_EQ(readText(t.path("ref.png")), before) << "the reference is untouched";
    EXPECT_FALSE(fs::exists(t.path("x.png"))) << "refused before anything is written";
    // --update-references is the run whose output is its reference.
    MeasuredRun u = t.inHere({"--headless", "--preset", "a.toml", "--out-dir", "refs", "--compare-dir", "refs",
                              "--update-references"});
    EXPECT_EQ(u.exit_code, 0) << u.err;
}

TEST(OutputsNeverInputs, PresetsTexturesModelsAndMergedReports) {
    RunFolder t("assets");
    fs::copy_file(t.path("ref.png"), t.path("tex.png"));
    t.preset("t.toml", std::string(kCube) + "[texture]\ndiffuse = \"tex.png\"\n");
    const std::string tex = readText(t.path("tex.png"));
    expectRefused(t.inHere({"--headless", "--preset", "t.toml", "--out", "./tex.png"}), "texture.diffuse");
    // A texture only the model file names (its MTL): known once the preset is prepared, still refused.
    writeFile(t.dir, "box.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl mat\nf 1/1 2/2 3/3\n");
    writeFile(t.dir, "m.mtl", "newmtl mat\nKd 1 1 1\nmap_Kd tex.png\n");
    t.preset("o.toml", "[mesh]\nsource = \"box.obj\"\n");
    expectRefused(t.inHere({"--headless", "--preset", "o.toml", "--out", "tex.png"}), "--out tex.png");
    EXPECT_EQ(readText(t.path("tex.png")), tex);
    // A batch: one preset's output (./tex.png of tex.toml) is another's texture.
    t.preset("tex.toml", kCube);
    expectRefused(t.inHere({"--headless", "--preset", "tex.toml", "--preset", "t.toml", "--out-dir", "."}), "--out ./tex.png");
    // A report being merged, and the report of a batch over one of its presets' files.
    ASSERT_EQ(t.inHere({"--headless", "--preset", "a.toml", "--out", "x.png", "--report", "r.json"}).exit_code, 0);
    const std::string report = readText(t.path("r.json"));
    expectRefused(t.inHere({"--merge-reports", "r.json", "--report", "./r.json"}), "a report being merged");
    EXPECT_EQ(readText(t.path("r.json")), report);
    // Saving a preset over itself is what --save-preset is for.
    EXPECT_EQ(t.inHere({"--headless", "--preset", "a.toml", "--save-preset", "./a.toml"}).exit_code, 0);
}

TEST(OutputsNeverInputs, VideoGoesThroughTheOutputChecks) {
    RunFolder t("video");
    ASSERT_EQ(::mkfifo(t.path("fifo.mp4").c_str(), 0644), 0);
    fs::create_symlink("nowhere/x.mp4", t.path("dangling.mp4"));
    fs::create_symlink("/dev/full", t.path("full.mp4"));
    for (const char* bad : {"fifo.mp4", "dangling.mp4", "full.mp4", "nofolder/x.mp4"}) {
        MeasuredRun r = t.inHere({"--headless", "--preset", "a.toml", "--video", bad});
        EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
        EXPECT_NE(r.err.find(std::string("--video ") + bad + ":"), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find("cannot start"), std::string::npos) << r.err;
    }
    EXPECT_EQ(fs::symlink_status(t.path("fifo.mp4")).type(), fs::file_type::fifo);
}

// A full disk as stdout is an environment fault (exit 1), for every output that goes there.
TEST(Stdout, AWriteErrorIsExitOne) {
    RunFolder t("stdout");
    ASSERT_EQ(t.inHere({"--headless", "--preset", "a.toml", "--out", "x.png", "--report", "r.json"}).exit_code, 0);
    for (const std::string& args : {std::string("--headless --preset a.toml --out -"),
                                    std::string("--headless --preset a.toml --probe 3,3"),
                                    std::string("--headless --mesh-info cube"), std::string("--merge-reports r.json"),
                                    std::string("--version"), std::string("--print-preset-reference")}) {
        const std::string cmd = "cd " + t.dir + " && " + playgroundBin() + " " + args + " > /dev/full 2> err.txt";
        const int status = std::system(cmd.c_str());
        EXPECT_EQ(WEXITSTATUS(status), 1) << args << ": " << readText(t.path("err.txt"));
        EXPECT_NE(readText(t.path("err.txt")).find("standard output"), std::string::npos) << args;
    }
}

}  // namespace
}  // namespace sp::test
