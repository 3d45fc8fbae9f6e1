// Headless rendering as a test tool (issue #13): comparison with references,
// reports, batches and shards, frame sequences, the command line (grading: grade_test.cpp).
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "batch/json.h"
#include "test_support.h"
#include "tool_dir.h"

namespace sp::test {
namespace {

namespace fs = std::filesystem;

// An empty scene: every pixel is the background, 0.5 grey -> 128 (round(0.5 * 255) = 128 in sRGB-less RGB8).
const char* kFlat = "objects = []\n[background]\ncolor = [0.5, 0.5, 0.5]\n[output]\nwidth = 20\nheight = 10\n";
const char* kBall = "[mesh]\nsource = \"sphere\"\nresolution = 32\n[output]\nwidth = 64\nheight = 48\n";

using Tool = ToolDir;

// A reference of another size is told from its header, never decoded: a PNG that claims 8192 x 8192
// (only its first 33 bytes here) is a size mismatch at once, both sizes named.
TEST(Compare, AReferenceOfAnotherSizeCostsItsHeaderOnly) {
    Tool t("compare_header");
    const std::string p = t.preset("ball.toml", kBall);
    std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + std::string("\0\0\0\x0dIHDR", 8);
    for (uint32_t side : {8192u, 8192u})
        for (int k = 3; k >= 0; --k) png += char((side >> (8 * k)) & 0xff);
    png += std::string("\x10\x06\0\0\0\0\0\0\0", 9);  // 16-bit RGBA; no CRC check, no pixels
    writeFile(t.dir, "huge.png", png);
    MeasuredRun r = runPlaygroundMeasured({"--headless", "--preset", p, "--compare", t.path("huge.png")}, 60);
    EXPECT_EQ(r.exit_code, 2) << r.err << r.out;
    EXPECT_NE((r.out + r.err).find("the reference is 8192x8192"), std::string::npos) << r.out << r.err;
    EXPECT_LT(r.peak_rss_kb, 600 * 1024) << "the reference was not decoded";
}

TEST(Compare, IdenticalShiftedNoisyAndResizedReferences) {
    Tool t("compare");
    const std::string p = t.preset("ball.toml", kBall);
    RunResult r = runPlayground({"--headless", "--preset", p, "--out", t.path("ref.png")});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    Image ref = loadPng(t.path("ref.png"));
    ASSERT_EQ(ref.width, 64);

    // The same render: exit 0, max 0.
    r = runPlayground({"--headless", "--preset", p, "--compare", t.path("ref.png")});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("max 0/255"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("1 rendered, 1 ok, 0 failed comparisons, 0 errors in "), std::string::npos) << r.out;

    // Shifted by one pixel: the sphere's edges differ, exit 3, and the figures say where.
    std::vector<uint8_t> shifted(ref.rgb.size());
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x)
            for (int c = 0; c < 3; ++c)
                shifted[(size_t(y) * 64 + size_t(x)) * 3 + c] = ref.rgb[(size_t(y) * 64 + size_t(std::max(0, x - 1))) * 3 + c];
    writeImage(t.dir, "shifted.png", 64, 48, shifted);
    r = runPlayground({"--headless", "--preset", p, "--compare", t.path("shifted.png"), "--diff", t.path("diff.png"),
                       "--report", t.path("r.json")});
    EXPECT_EQ(r.exit_code, 3) << r.err << r.out;
    EXPECT_NE(r.out.find("1 failed comparison"), std::string::npos) << r.out;
    const json::Json rep = readJson(t.path("r.json"));
    const json::Json& e = rep.at("results").at(0);
    EXPECT_EQ(e.at("status").get<std::string>(), "failed");
    ASSERT_TRUE(e.contains("compare"));
    const json::Json& c = e.at("compare");
    EXPECT_GT(c.at("max_diff").get<double>(), 3);
    EXPECT_GT(c.at("failing_pixels").get<double>(), 10);
    EXPECT_GE(c.at("worst").at("x").get<double>(), 0);
    Image diff = loadPng(t.path("diff.png"));
    ASSERT_EQ(diff.width, 64);
    // Where the images agree the diff is the render at a quarter: darker than it.
    EXPECT_LE(diff.rgb[0], ref.rgb[0] / 4 + 1);

    // Noise of +-2 on every pixel: under the default 3, exit 0; over --fail 1, exit 3; allowed on
    // every pixel with --fail-percent 100.
    std::vector<uint8_t> noisy = ref.rgb;
    for (size_t i = 0; i < noisy.size(); ++i) noisy[i] = uint8_t(std::clamp(int(noisy[i]) + int(i % 5) - 2, 0, 255));
    writeImage(t.dir, "noisy.png", 64, 48, noisy);
    EXPECT_EQ(runPlayground({"--headless", "--preset", p, "--compare", t.path("noisy.png")}).exit_code, 0);
    EXPECT_EQ(runPlayground({"--headless", "--preset", p, "--compare", t.path("noisy.png"), "--fail", "1"}).exit_code, 3);
    EXPECT_EQ(runPlayground({"--headless", "--preset", p, "--compare", t.path("noisy.png"), "--fail", "1",
                             "--fail-percent", "100"})
                  .exit_code,
              0);
    // A warning prints and passes.
    r = runPlayground({"--headless", "--preset", p, "--compare", t.path("noisy.png"), "--warn", "1"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.err.find("warning: max 2/255"), std::string::npos) << r.err;

    // Another size: bad input, with both sizes named.
    r = runPlayground({"--headless", "--preset", p, "--compare", t.path("ref.png"), "--width", "32"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.out.find("the render is 32x48 but the reference is 64x48"), std::string::npos) << r.out << r.err;
    // --diff and --update-references need a reference to compare with.
    EXPECT_EQ(runPlayground({"--headless", "--preset", p, "--out", t.path("x.png"), "--diff", t.path("d.png")}).exit_code, 2);
    // No reference: bad input, saying how to make one.
    r = runPlayground({"--headless", "--preset", p, "--compare", t.path("none.png")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("no reference " + t.path("none.png") + " (--update-references writes it)"), std::string::npos)
        << r.err;
    r = runPlayground({"--headless", "--preset", p, "--compare", t.path("none.png"), "--update-references"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(loadPng(t.path("none.png")).rgb, ref.rgb);
}

TEST(Compare, TheDiffImageIsMidGreyAtTheThreshold) {
    Tool t("diff_grey");
    const std::string p = t.preset("flat.toml", kFlat);
    ASSERT_EQ(runPlayground({"--headless", "--preset", p, "--out", t.path("flat.png")}).exit_code, 0);
    Image flat = loadPng(t.path("flat.png"));
    ASSERT_EQ(flat.width, 20);
    const int v = flat.rgb[0];
    std::vector<uint8_t> ref = flat.rgb;
    ref[(2 * 20 + 5) * 3 + 0] = uint8_t(v + 10);  // (5, 2): red differs by 10 = the threshold
    ref[(7 * 20 + 9) * 3 + 2] = uint8_t(v - 40);  // (9, 7): blue by 40, over twice the threshold
    writeImage(t.dir, "ref.png", 20, 10, ref);
    RunResult r = runPlayground({"--headless", "--preset", p, "--compare", t.path("ref.png"), "--fail", "10", "--diff",
                                 t.path("diff.png")});
    EXPECT_EQ(r.exit_code, 3) << r.err << r.out;  // (9, 7) fails
    EXPECT_NE(r.out.find("1 pixel (0.500%) over 10/255, worst at (9, 7)"), std::string::npos) << r.out;
    Image d = loadPng(t.path("diff.png"));
    EXPECT_EQ(d.rgb[(2 * 20 + 5) * 3], 128);
    EXPECT_EQ(d.rgb[(7 * 20 + 9) * 3], 255);
    EXPECT_EQ(d.rgb[0], (v + 2) / 4);  // round(v / 4)
}

TEST(Batch, AllRecursesAndTheReportsNameEveryPreset) {
    Tool t("batch");
    fs::create_directories(t.path("in/sub/deeper"));
    writeFile(t.path("in"), "a.toml", kFlat);
    writeFile(t.path("in/sub"), "b.toml", kBall);
    writeFile(t.path("in/sub/deeper"), "c.toml", "[output]\nwidth = -1\n");
    RunResult r = runPlayground({"--headless", "--all", t.path("in"), "--out-dir", t.path("out"), "--report",
                                 t.path("r.json")});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(fs::exists(t.path("out/a.png")));
    EXPECT_TRUE(fs::exists(t.path("out/sub/b.png")));
    EXPECT_NE(r.out.find("3 rendered, 2 ok, 0 failed comparisons, 1 error in "), std::string::npos) << r.out;
    const json::Json rep = readJson(t.path("r.json"));
    ASSERT_EQ(rep.at("results").size(), 3u);
    std::set<std::string> names;
    for (const auto& e : rep.at("results")) names.insert(e.at("name").get<std::string>());
    EXPECT_EQ(names, (std::set<std::string>{"a.toml", "sub/b.toml", "sub/deeper/c.toml"}));
    const json::Json& bad = rep.at("results")[2];
    EXPECT_EQ(bad.at("status").get<std::string>(), "error");
    EXPECT_NE(bad.at("error").get<std::string>().find("c.toml:2:9: output.width"), std::string::npos);
    EXPECT_EQ(rep.at("summary").at("errors").get<double>(), 1);

    // References in the same layout: all pass; then one differs and the JUnit report says so.
    fs::remove(t.path("in/sub/deeper/c.toml"));
    r = runPlayground({"--headless", "--all", t.path("in"), "--compare-dir", t.path("out")});
    EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
    writeFile(t.path("in/sub"), "b.toml", std::string(kBall) + "[material]\ncolor = [0.2, 0.9, 0.2]\n");
    r = runPlayground({"--headless", "--all", t.path("in"), "--compare-dir", t.path("out"), "--diff", t.path("diffs"),
                       "--report", t.path("r.xml")});
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_TRUE(fs::exists(t.path("diffs/sub/b.png")));
    EXPECT_FALSE(fs::exists(t.path("diffs/a.png"))) << "an identical image gets no diff";
    const std::string xml = readText(t.path("r.xml"));
    EXPECT_NE(xml.find("<testsuites name=\"shader-playground\" tests=\"2\" failures=\"1\" errors=\"0\""), std::string::npos)
        << xml;
    EXPECT_NE(xml.find("<testcase classname=\"presets.sub\" name=\"b.toml\""), std::string::npos) << xml;
    EXPECT_EQ(countOccurrences(xml, "<failure "), 1);
    EXPECT_EQ(countOccurrences(xml, "<testcase "), 2);
}

TEST(Batch, SeveralPresetsAListAndShardsCoverTheSetOnce) {
    Tool t("shards");
    std::vector<std::string> all;
    std::string list = "# a comment, then a blank line\n\n";
    for (int i = 0; i < 7; ++i) {
        const std::string name = "p" + std::to_string(i) + ".toml";
        all.push_back(t.preset(name, std::string(kFlat)));
        list += all.back() + "\n";
    }
    writeFile(t.dir, "list.txt", list);
    std::multiset<std::string> rendered;
    std::vector<std::string> reports;
    for (int i = 1; i <= 3; ++i) {
        const std::string rep = t.path("shard" + std::to_string(i) + ".json");
        RunResult r = runPlayground({"--headless", "--list", t.path("list.txt"), "--shard", std::to_string(i) + "/3",
                                     "--out-dir", t.path("out"), "--report", rep});
        EXPECT_EQ(r.exit_code, 0) << r.err;
        const json::Json report = readJson(rep);
        for (const auto& e : report.at("results")) rendered.insert(e.at("preset").get<std::string>());
        reports.push_back(rep);
    }
    EXPECT_EQ(rendered.size(), all.size());
    for (const std::string& p : all) EXPECT_EQ(rendered.count(p), 1u) << p;
    // The merged report holds them all.
    std::vector<std::string> args = {"--merge-reports"};
    args.insert(args.end(), reports.begin(), reports.end());
    args.insert(args.end(), {"--report", t.path("merged.xml")});
    RunResult m = runPlayground(args);
    EXPECT_EQ(m.exit_code, 0) << m.err;
    EXPECT_NE(m.out.find("7 rendered, 7 ok, 0 failed comparisons, 0 errors"), std::string::npos) << m.out;
    EXPECT_EQ(countOccurrences(readText(t.path("merged.xml")), "<testcase "), 7);
    // Merged in any order, the shards are the unsharded run: the same entries in the same order, the
    // thresholds kept (the seconds aside).
    RunResult whole = runPlayground({"--headless", "--list", t.path("list.txt"), "--out-dir", t.path("renders"), "--report",
                                     t.path("whole.json"), "--compare-dir", t.path("out"), "--fail", "7"});
    EXPECT_EQ(whole.exit_code, 0) << whole.err;
    std::vector<std::string> compared;
    for (int i = 3; i >= 1; --i) {
        compared.push_back(t.path("c" + std::to_string(i) + ".json"));
        EXPECT_EQ(runPlayground({"--headless", "--list", t.path("list.txt"), "--shard", std::to_string(i) + "/3", "--out-dir",
                                 t.path("renders"), "--report", compared.back(), "--compare-dir", t.path("out"), "--fail", "7"})
                      .exit_code,
                  0);
    }
    std::vector<std::string> merge = {"--merge-reports"};
    merge.insert(merge.end(), compared.begin(), compared.end());
    merge.insert(merge.end(), {"--report", t.path("merged.json")});
    EXPECT_EQ(runPlayground(merge).exit_code, 0);
    auto entries = [&](const std::string& path) {
        json::Json r = readJson(path);
        for (auto& e : r.at("results")) e.erase("seconds");
        return std::make_pair(r.at("results"), r.at("thresholds"));
    };
    EXPECT_EQ(entries(t.path("merged.json")), entries(t.path("whole.json")));
    EXPECT_EQ(readJson(t.path("merged.json")).at("thresholds").at("fail").get<double>(), 7);
    // A report that says a render took 3e29 s is not one this program wrote: refused naming the value.
    writeFile(t.dir, "absurd.json", "{\"results\": [{\"name\": \"a\", \"status\": \"ok\", \"seconds\": 3e29}]}");
    RunResult absurd = runPlayground({"--merge-reports", t.path("absurd.json")});
    EXPECT_EQ(absurd.exit_code, 2);
    EXPECT_NE(absurd.err.find("3e+29 is not a duration"), std::string::npos) << absurd.err;
    // What is wrong with an entry is told at its line and column, as a JSON error is.
    writeFile(t.dir, "maybe.json", "{\"results\": [\n  {\"name\": \"a\", \"status\": \"ok\"},\n  {\"name\": \"b\", \"status\": \"maybe\"}]}");
    RunResult maybe = runPlayground({"--merge-reports", t.path("maybe.json")});
    EXPECT_EQ(maybe.exit_code, 2);
    EXPECT_NE(maybe.err.find("maybe.json:3:3: entry \"b\": status \"maybe\" is not ok, failed or error"), std::string::npos)
        << maybe.err;
    // Several --preset, and a list on stdin.
    RunResult two = runPlayground({"--headless", "--preset", all[0], "--preset", all[1], "--out-dir", t.path("two")});
    EXPECT_EQ(two.exit_code, 0) << two.err;
    EXPECT_TRUE(fs::exists(t.path("two/p0.png")) && fs::exists(t.path("two/p1.png")));
    const std::string cmd = "env -u DISPLAY " + playgroundBin() + " --headless --list - --out-dir " + t.path("stdin") +
                            " < " + t.path("list.txt") + " > /dev/null 2>&1";
    EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0);
    EXPECT_TRUE(fs::exists(t.path("stdin/p6.png")));
}

// A preset whose shader never finishes stops the GL thread inside the driver: at --timeout the batch
// goes on in a fresh process from the next preset, and the report names every preset.
TEST(Batch, APresetThatHangsDoesNotStopTheBatch) {
    Tool t("timeout");
    std::string loop = "#version 330 core\nout vec4 FragColor;\nvoid main() {\nfloat x = gl_FragCoord.x;\nwhile (true) {\n";
    for (int i = 0; i < 64; ++i) loop += "  x = fract(x * 1." + std::to_string(10 + i) + " + 0.1);\n";
    loop += "  if (x > 2.0) break;\n}\nFragColor = vec4(x);\n}\n";
    writeFile(t.dir, "loop.frag", loop);
    fs::create_directories(t.path("in"));
    const std::string hang = "[shading]\nmodel = \"custom\"\nvertex = \"" + sourceDir() + "/presets/custom/wave.vert\"\n"
                             "fragment = \"" + t.path("loop.frag") + "\"\n[output]\nwidth = 128\nheight = 128\n";
    writeFile(t.path("in"), "a.toml", kFlat);
    writeFile(t.path("in"), "b.toml", hang);
    writeFile(t.path("in"), "c.toml", kFlat);
    writeFile(t.path("in"), "d.toml", hang);
    writeFile(t.path("in"), "e.toml", kBall);
    MeasuredRun r = runPlaygroundMeasured({"--headless", "--all", t.path("in"), "--out-dir", t.path("out"), "--timeout",
                                           "2", "--report", t.path("r.json")},
                                          90);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    const json::Json rep = readJson(t.path("r.json"));
    const auto& results = rep.at("results");
    ASSERT_EQ(results.size(), 5u) << readText(t.path("r.json"));
    const char* want[] = {"ok", "error", "ok", "error", "ok"};
    for (size_t i = 0; i < 5; ++i) EXPECT_EQ(results[i].at("status").get<std::string>(), want[i]) << i;
    EXPECT_NE(results[1].at("error").get<std::string>().find("b.toml: render timed out after 2 s"), std::string::npos);
    EXPECT_NE(results[3].at("error").get<std::string>().find("d.toml: render timed out after 2 s"), std::string::npos);
    EXPECT_TRUE(fs::exists(t.path("out/c.png")));
    EXPECT_TRUE(fs::exists(t.path("out/e.png")));
    EXPECT_NE(r.out.find("5 rendered, 3 ok, 0 failed comparisons, 2 errors"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("[5/5]"), std::string::npos) << r.out;
}

TEST(Output, TheExtensionIsCheckedAndDashIsStdout) {
    Tool t("out");
    const std::string p = t.preset("flat.toml", kFlat);
    RunResult r = runPlayground({"--headless", "--preset", p, "--out", t.path("a.jpg")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--out " + t.path("a.jpg") + ": the image is written as PNG"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(t.path("a.jpg")));
    // A reference is read, not written: the message says what a reference must be.
    r = runPlayground({"--headless", "--preset", p, "--compare", t.path("ref.jpg")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--compare " + t.path("ref.jpg") + ": a reference is a PNG image"), std::string::npos) << r.err;
    r = runPlayground({"--headless", "--preset", p, "--out", "-"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    ASSERT_GT(r.out.size(), 8u);
    EXPECT_EQ(r.out.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_FALSE(fs::exists("-"));
}

// A custom fragment shader that shows its `time` uniform as grey: fract(time).
const char* kTimeFrag =
    "#version 330 core\nuniform float time;\nout vec4 FragColor;\nvoid main() { FragColor = vec4(vec3(fract(time)), 1.0); }\n";

TEST(Animation, FrameKIsTheSameAloneAndInTheSequence) {
    Tool t("animation");
    const std::string p = t.preset("turn.toml",
                                   "[mesh]\nsource = \"cube\"\n[camera]\nposition = [0, 1.5, 4]\n[output]\nwidth = 48\n"
                                   "height = 32\n[animation]\nduration = 1\nfps = 8\ncamera = \"turntable\"\n"
                                   "light = { index = 0, orbit = true, turns = 1 }\nobjects.0.rotate_per_second = [0, 30, 0]\n");
    RunResult r = runPlayground({"--headless", "--preset", p, "--out", t.path("f_%03d.png")});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (int k = 0; k < 8; ++k) EXPECT_TRUE(fs::exists(t.path("f_00" + std::to_string(k) + ".png"))) << k;
    EXPECT_FALSE(fs::exists(t.path("f_008.png")));
    ASSERT_EQ(runPlayground({"--headless", "--preset", p, "--frame", "5", "--out", t.path("alone.png")}).exit_code, 0);
    EXPECT_EQ(loadPng(t.path("alone.png")).rgb, loadPng(t.path("f_005.png")).rgb);
    // The frames differ from one another: something moves.
    EXPECT_NE(loadPng(t.path("f_000.png")).rgb, loadPng(t.path("f_002.png")).rgb);
    // --frames N overrides the duration.
    ASSERT_EQ(runPlayground({"--headless", "--preset", p, "--frames", "3", "--out", t.path("g%d.png")}).exit_code, 0);
    EXPECT_TRUE(fs::exists(t.path("g2.png")));
    EXPECT_FALSE(fs::exists(t.path("g3.png")));
}

TEST(Animation, TheTimeUniformIsFrameOverFps) {
    Tool t("time_uniform");
    writeFile(t.dir, "time.frag", kTimeFrag);
    const std::string p = t.preset("time.toml", "[shading]\nmodel = \"custom\"\nvertex = \"" + sourceDir() +
                                                    "/presets/custom/wave.vert\"\nfragment = \"time.frag\"\n[output]\n"
                                                    "width = 16\nheight = 16\n[animation]\nfps = 10\n");
    ASSERT_EQ(runPlayground({"--headless", "--preset", p, "--frame", "3", "--out", t.path("f3.png")}).exit_code, 0);
    Image img = loadPng(t.path("f3.png"));
    EXPECT_NEAR(img.at(8, 8).x, 0.3f, 1.0f / 255.0f);  // t = 3 / 10
    // time = false holds it at 0.
    ASSERT_EQ(runPlayground({"--headless", "--preset", p, "--frame", "3", "--set", "animation.time=false", "--out",
                             t.path("held.png")})
                  .exit_code,
              0);
    EXPECT_NEAR(loadPng(t.path("held.png")).at(8, 8).x, 0.0f, 1.0f / 255.0f);
}

TEST(Animation, ABadTrackNamesItsLine) {
    Tool t("bad_track");
    const std::string p = t.preset("bad.toml", "[animation]\nduration = 1\nobjects.3.rotate_per_second = [0, 1, 0]\n");
    RunResult r = runPlayground({"--headless", "--preset", p, "--out", t.path("x.png")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("bad.toml:3:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("animation.objects.3"), std::string::npos) << r.err;
}

TEST(Animation, VideoGoesThroughFfmpegOrSaysItIsMissing) {
    Tool t("video");
    const std::string p = t.preset("turn.toml", "[mesh]\nsource = \"cube\"\n[output]\nwidth = 33\nheight = 24\n"
                                                "[animation]\nduration = 0.5\nfps = 10\ncamera = \"turntable\"\n");
    // Without ffmpeg on PATH: an environment fault, with what to install.
    const std::string cmd = "env -u DISPLAY PATH=/nonexistent " + playgroundBin() + " --headless --preset " + p +
                            " --video " + t.path("none.mp4") + " 2> " + t.path("err.txt");
    EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 1);
    EXPECT_NE(readText(t.path("err.txt")).find("ffmpeg is not installed"), std::string::npos);
    EXPECT_FALSE(fs::exists(t.path("none.mp4")));
    if (std::system("command -v ffmpeg > /dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not installed here";
    RunResult r = runPlayground({"--headless", "--preset", p, "--video", t.path("film.mp4")});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string film = readText(t.path("film.mp4"));
    ASSERT_GT(film.size(), 12u);
    EXPECT_EQ(film.substr(4, 4), "ftyp");
}

TEST(CommandLine, VersionHelpAndTypos) {
    RunResult v = runPlayground({"--version"});
    EXPECT_EQ(v.exit_code, 0);
    EXPECT_EQ(v.out.rfind("shader-playground 0.", 0), 0u) << v.out;
    RunResult h = runPlayground({"--help"});
    EXPECT_EQ(h.exit_code, 0);
    for (const char* s : {"Exit codes:", "0  success", "1  environment", "2  bad input", "3  a comparison failed",
                          "--fail-percent", "--shard", "--video", "--grade"})
        EXPECT_NE(h.out.find(s), std::string::npos) << s;
    EXPECT_GE(countOccurrences(h.out, "\n  shader-playground ") + countOccurrences(h.out, "\n  parallel "), 5);
    EXPECT_NE(h.out.find("--fail T:FLOAT in [0 - 255]=3"), std::string::npos) << "defaults are shown, e.g. --fail's";
    RunResult typo = runPlayground({"--preest", "x.toml"});
    EXPECT_EQ(typo.exit_code, 2);
    EXPECT_NE(typo.err.find("--preest: unknown option; did you mean --preset?"), std::string::npos) << typo.err;
}

TEST(CommandLine, AShippedPresetIsFoundByNameFromAnyFolder) {
    Tool t("by_name");
    MeasuredRun r = runPlaygroundMeasured({"--headless", "--preset", "toon.toml", "--out", t.path("toon.png"), "--width",
                                           "32", "--height", "18"},
                                          60, "/");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(t.path("toon.png")));
}

}  // namespace
}  // namespace sp::test
