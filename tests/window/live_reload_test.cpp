// Live reload in the real window: every way an editor saves shows within a
// second, a broken save keeps the last picture and the process alive, a burst
// of saves ends on the last, include errors name the included file and line.
#include <chrono>
#include <functional>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

#include <gtest/gtest.h>

#include "window_driver.h"

namespace sp::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A preset whose custom fragment shader paints one colour, taken from an
// included file, so each save is visible as the window's centre pixel.
struct ShaderProject {
    std::string dir, preset, frag, include;

    explicit ShaderProject(const std::string& name) {
        dir = scratchDir("live_reload/" + name);
        for (auto& e : fs::directory_iterator(dir)) fs::remove_all(e.path());
        writeFile(dir, "solid.vert",
                  "#version 330 core\nlayout(location = 0) in vec3 position;\nuniform mat4 model;\n"
                  "uniform mat4 view;\nuniform mat4 projection;\n"
                  "void main() { gl_Position = projection * view * model * vec4(position, 1.0); }\n");
        include = writeFile(dir, "colour.glsl", colourFile(0.2f, 0.4f, 0.6f));
        frag = writeFile(dir, "solid.frag", fragmentFile(""));
        preset = writeFile(dir, "live.toml",
                           "[mesh]\nsource = \"quad\"\n[camera]\nposition = [0, 0, 1.5]\n"
                           "[shading]\nmodel = \"custom\"\nvertex = \"solid.vert\"\nfragment = \"solid.frag\"\n");
    }
    static std::string colourFile(float r, float g, float b) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "// the colour the quad is painted\nconst vec3 paint = vec3(%.3f, %.3f, %.3f);\n", r, g,
                      b);
        return buf;
    }
    static std::string fragmentFile(const std::string& extra) {
        return "#version 330 core\n#include \"colour.glsl\"\nlayout(location = 0) out vec4 FragColor;\n"
               "void main() { FragColor = vec4(paint, 1.0)" + extra + "; }\n";
    }
};

bool near(const glm::vec3& a, const glm::vec3& b) { return glm::all(glm::lessThan(glm::abs(a - b), glm::vec3(2.5f / 255.0f))); }

// Photographs until the centre shows `want`; the seconds it took, or -1 after `limit`.
// How long the colour took to show, or -1 when it did not within `limit`. The limit is generous for
// a loaded machine (the suite passes with two CPU hogs beside it): how fast a save shows is
// measured by bench/reload_bench.sh, not asserted here.
double waitForColour(PlaygroundWindow& w, const glm::vec3& want, double limit = 15.0) {
    auto start = Clock::now();
    for (;;) {
        Image img = w.photograph();
        double t = std::chrono::duration<double>(Clock::now() - start).count();
        if (!img.empty() && near(img.at(img.width / 2, img.height / 2), want)) return t;
        if (t > limit) return -1.0;
        settle(0.05);
    }
}

glm::vec3 centre(PlaygroundWindow& w) {
    Image img = w.photograph();
    return img.empty() ? glm::vec3(-1) : img.at(img.width / 2, img.height / 2);
}

TEST(LiveReload, EverySaveStyleShows) {
    ShaderProject p("styles");
    std::system(("cd '" + p.dir + "' && git init -q . && git add -A && git -c user.email=t@t -c user.name=t commit -qm base")
                    .c_str());
    PlaygroundWindow w({"--preset", p.preset, "--hide-ui"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    ASSERT_GE(waitForColour(w, {0.2f, 0.4f, 0.6f}), 0.0) << w.readLog();

    struct Style {
        const char* name;
        std::function<void(const std::string& path, const std::string& text)> save;
    };
    const Style styles[] = {
        {"in place", [](const std::string& path, const std::string& text) {
             std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);  // no truncation
             f.write(text.data(), std::streamsize(text.size()));
         }},
        {"truncate + write", [](const std::string& path, const std::string& text) {
             std::ofstream f(path, std::ios::trunc | std::ios::binary);
             f << text;
         }},
        {"rename over", [](const std::string& path, const std::string& text) {
             std::string tmp = path + ".new";
             std::ofstream(tmp, std::ios::binary) << text;
             fs::rename(tmp, path);
         }},
        {"sed -i", [](const std::string& path, const std::string& text) {
             std::regex number(R"(vec3\(([0-9.]+), ([0-9.]+), ([0-9.]+)\))");
             std::smatch m;
             ASSERT_TRUE(std::regex_search(text, m, number));
             std::string cmd = "sed -i 's/const vec3 paint = .*/const vec3 paint = " + m[0].str() + ";/' '" + path + "'";
             std::system(cmd.c_str());
         }},
        {"delete + recreate", [](const std::string& path, const std::string& text) {
             fs::remove(path);
             settle(0.1);
             std::ofstream(path, std::ios::binary) << text;
         }},
        {"cp over", [](const std::string& path, const std::string& text) {
             std::string other = fs::path(path).parent_path().string() + "/elsewhere.txt";
             std::ofstream(other, std::ios::binary) << text;
             std::system(("cp '" + other + "' '" + path + "'").c_str());
         }},
    };
    float shade = 0.1f;
    for (const Style& s : styles) {
        shade += 0.1f;
        glm::vec3 want(shade, 0.9f - shade, 0.5f);
        s.save(p.include, ShaderProject::colourFile(want.r, want.g, want.b));
        double t = waitForColour(w, want);
        EXPECT_GE(t, 0.0) << s.name << ": the new colour never showed\n" << w.readLog();
        RecordProperty(std::string("seconds_") + s.name, std::to_string(t));
    }
    // git checkout brings back the committed colour.
    std::system(("cd '" + p.dir + "' && git checkout -q -- colour.glsl").c_str());
    double t = waitForColour(w, {0.2f, 0.4f, 0.6f});
    EXPECT_GE(t, 0.0) << "git checkout: never showed\n" << w.readLog();
    EXPECT_EQ(w.close(), 0);
}

TEST(LiveReload, BrokenSaveKeepsThePictureAndTheFixShows) {
    ShaderProject p("broken");
    PlaygroundWindow w({"--preset", p.preset, "--hide-ui"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    ASSERT_GE(waitForColour(w, {0.2f, 0.4f, 0.6f}), 0.0);
    writeFile(p.dir, "solid.frag", ShaderProject::fragmentFile(" * undefined_name"));
    settle(1.0);
    EXPECT_TRUE(near(centre(w), {0.2f, 0.4f, 0.6f})) << "the last good program should keep drawing";
    std::string log = w.readLog();
    EXPECT_NE(log.find(p.frag + ":4: error:"), std::string::npos) << log;  // main() is line 4
    EXPECT_NE(log.find("undefined_name"), std::string::npos) << log;
    writeFile(p.dir, "solid.frag", ShaderProject::fragmentFile(" * vec4(0.5, 0.5, 0.5, 1.0)"));
    EXPECT_GE(waitForColour(w, {0.1f, 0.2f, 0.3f}), 0.0) << w.readLog();
    EXPECT_EQ(w.close(), 0);
}

TEST(LiveReload, IncludeErrorsNameTheIncludedFileAndLine) {
    ShaderProject p("include_error");
    PlaygroundWindow w({"--preset", p.preset, "--hide-ui"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    ASSERT_GE(waitForColour(w, {0.2f, 0.4f, 0.6f}), 0.0);
    writeFile(p.dir, "colour.glsl", "// the colour\n\nconst vec3 paint = vec3(0.1, 0.2) + nope;\n");
    settle(1.0);
    EXPECT_TRUE(near(centre(w), {0.2f, 0.4f, 0.6f}));
    std::string log = w.readLog();
    EXPECT_NE(log.find(p.include + ":3: error:"), std::string::npos) << log;
    EXPECT_EQ(w.close(), 0);
}

TEST(LiveReload, DeletedFileKeepsTheProgramAndSaysItIsGone) {
    ShaderProject p("deleted");
    PlaygroundWindow w({"--preset", p.preset, "--hide-ui"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    ASSERT_GE(waitForColour(w, {0.2f, 0.4f, 0.6f}), 0.0);
    fs::remove(p.frag);
    settle(1.0);
    EXPECT_TRUE(near(centre(w), {0.2f, 0.4f, 0.6f}));
    EXPECT_NE(w.readLog().find("gone"), std::string::npos) << w.readLog();
    writeFile(p.dir, "solid.frag", ShaderProject::fragmentFile(" * vec4(0.5, 0.5, 0.5, 1.0)"));
    EXPECT_GE(waitForColour(w, {0.1f, 0.2f, 0.3f}), 0.0) << w.readLog();
    EXPECT_EQ(w.close(), 0);
}

TEST(LiveReload, ABurstOfSavesEndsOnTheLast) {
    ShaderProject p("burst");
    PlaygroundWindow w({"--preset", p.preset, "--hide-ui"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    ASSERT_GE(waitForColour(w, {0.2f, 0.4f, 0.6f}), 0.0);
    const std::string before = w.readLog();
    // 100 saves as fast as they can go, each a complete file (rename over).
    for (int i = 1; i <= 100; ++i) {
        std::string tmp = p.include + ".tmp";
        std::ofstream(tmp) << ShaderProject::colourFile(i / 100.0f, 0.5f, 1.0f - i / 100.0f);
        fs::rename(tmp, p.include);
    }
    double t = waitForColour(w, {1.0f, 0.5f, 0.0f});
    EXPECT_GE(t, 0.0) << w.readLog();
    settle(0.5);
    EXPECT_TRUE(near(centre(w), {1.0f, 0.5f, 0.0f}));
    std::string log = w.readLog().substr(before.size());
    const int reloads = countOccurrences(log, "reload: " + p.include);
    EXPECT_GE(reloads, 1);
    EXPECT_LE(reloads, 5) << "a burst should be one reload (or a few), not one per save:\n" << log;
    EXPECT_EQ(w.close(), 0);
}

TEST(LiveReload, PresetEditsReloadAndABrokenPresetKeepsTheScene) {
    ShaderProject p("preset_edit");
    PlaygroundWindow w({"--preset", p.preset, "--hide-ui"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    ASSERT_GE(waitForColour(w, {0.2f, 0.4f, 0.6f}), 0.0);
    // Move the camera away: the quad no longer covers the centre... after a broken edit it still does.
    std::string text = readText(p.preset);
    writeFile(p.dir, "live.toml", text + "[fog]\ndensity = 1\n");
    settle(1.0);
    EXPECT_TRUE(near(centre(w), {0.2f, 0.4f, 0.6f}));
    writeFile(p.dir, "live.toml", text + "[background]\ncolor = [1.0, 0.0, 1.0]\n[transform]\ntranslate = [5, 0, 0]\n");
    EXPECT_GE(waitForColour(w, {1.0f, 0.0f, 1.0f}), 0.0) << w.readLog();
    EXPECT_EQ(w.close(), 0);
}

TEST(LiveReload, SoakThroughTheWindowKeepsMemoryFlat) {
    ShaderProject p("soak");
    PlaygroundWindow w({"--preset", p.preset, "--hide-ui"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    ASSERT_GE(waitForColour(w, {0.2f, 0.4f, 0.6f}), 0.0);
    // Each save waits for its own reload (the log's line), so the count is the saves made whatever
    // the machine's load: a save made while the last one is still settling would be one reload of both.
    const std::string reload_line = "reload: " + p.include;
    int reloads = countOccurrences(w.readLog(), reload_line), missed = 0;
    auto save = [&](int i) {
        std::string tmp = p.include + ".tmp";
        std::ofstream(tmp) << ShaderProject::colourFile((i % 50) / 50.0f, 0.5f, 0.25f) << "// save " << i << "\n";
        fs::rename(tmp, p.include);
        const auto deadline = Clock::now() + std::chrono::seconds(20);
        while (countOccurrences(w.readLog(), reload_line) <= reloads && Clock::now() < deadline) settle(0.01);
        const int now = countOccurrences(w.readLog(), reload_line);
        missed += now > reloads ? 0 : 1;
        reloads = now;
    };
    for (int i = 0; i < 50; ++i) save(i);
    settle(0.3);
    const long warm = w.residentKiB();
    const int before = reloads;
    for (int i = 50; i < 1050; ++i) save(i);
    settle(0.3);
    const long after = w.residentKiB();
    ASSERT_GT(warm, 0);
    RecordProperty("rss_warm_kib", int(warm));
    RecordProperty("rss_after_kib", int(after));
    // 1,000 reloads through the watcher, the renderer and the UI: within 8 MiB.
    EXPECT_LT(after - warm, 8192) << "RSS grew from " << warm << " to " << after << " KiB";
    EXPECT_EQ(missed, 0) << "saves that never reloaded";
    EXPECT_EQ(reloads - before, 1000) << "each save should be one reload";
    EXPECT_EQ(w.close(), 0);
}

}  // namespace
}  // namespace sp::test

// Issue #9: hostile saves, runaway shaders and vanishing folders, in the window.
namespace sp::test {
namespace {

TEST(HostileReload, HugeLinesSavedWhileTheWindowRunsKeepItAlive) {
    ShaderProject p("hostile_lines");
    PlaygroundWindow w({"--preset", p.preset, "--hide-ui"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    ASSERT_GE(waitForColour(w, {0.2f, 0.4f, 0.6f}), 0.0) << w.readLog();
    const std::string lines[] = {
        std::string(40000, ' '),
        "float " + std::string(100000, 'a') + ";",
        "uniform float k; // ui: " + std::string(100000, '7'),
        "#include \"" + std::string(100000, 'a') + "\"",
    };
    for (const std::string& line : lines) {
        writeFile(p.dir, "solid.frag", "#version 330 core\n" + line + "\n" + ShaderProject::fragmentFile("").substr(18));
        settle(0.5);
        ASSERT_GT(w.residentKiB(), 0) << "the window died on a " << line.size() << "-character line\n" << w.readLog();
    }
    // Still the last good picture, and a good save still shows.
    writeFile(p.dir, "colour.glsl", ShaderProject::colourFile(0.9f, 0.1f, 0.3f));
    writeFile(p.dir, "solid.frag", ShaderProject::fragmentFile(""));
    EXPECT_GE(waitForColour(w, {0.9f, 0.1f, 0.3f}), 0.0) << w.readLog();
    EXPECT_EQ(w.close(), 0);
}

// The slowest interval between two swaps that --log-frame-times reported on closing; -1 if none.
double slowestFrameMs(const std::string& log) {
    const std::string tag = "frame-time-slowest-ms: ";
    const size_t at = log.rfind(tag);
    return at == std::string::npos ? -1.0 : std::atof(log.c_str() + at + tag.size());
}

TEST(HostileReload, RunawayShaderIsRejectedAndTheLastGoodProgramKeepsDrawing) {
    ShaderProject p("hostile_loop");
    // --log-frame-times: the window draws continuously and says on closing how long its slowest frame took.
    PlaygroundWindow w({"--preset", p.preset, "--hide-ui", "--log-frame-times"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    ASSERT_GE(waitForColour(w, {0.2f, 0.4f, 0.6f}), 0.0) << w.readLog();
    // llvmpipe ends the loop after 65,535 turns. With 16 statements the 64x64 test frame took about
    // 2 s here, sometimes past the 2 s watchdog (rejected: it did not finish) and sometimes just under
    // it (rejected: a frame of the window's size would take minutes); 32 take about twice that, so a
    // machine with 8 times the cores still needs over 0.2 s, which the projection catches. Either
    // way the program must not be drawn.
    std::string loop = "float x = gl_FragCoord.x;\nwhile (true) {\n";
    for (int i = 0; i < 32; ++i) loop += "  x = fract(x * 1." + std::to_string(10 + i) + " + 0.1);\n";
    loop += "  if (x > 2.0) break;\n}\n";
    writeFile(p.dir, "solid.frag", "#version 330 core\n#include \"colour.glsl\"\nlayout(location = 0) out vec4 FragColor;\n"
                                   "void main() {\n" + loop + "FragColor = vec4(vec3(x), 1.0); }\n");
    const auto start = Clock::now();
    std::string log;
    while (Clock::now() - start < std::chrono::seconds(40) && log.find("program rejected") == std::string::npos) {
        settle(0.5);
        log = w.readLog();
    }
    const bool timed_out =
        log.find("solid.frag: program rejected: it did not finish drawing a 64x64 test frame in 2 s") != std::string::npos;
    const bool too_slow = log.find("solid.frag: program rejected: a 64x64 test frame took ") != std::string::npos &&
                          log.find(" pixels would take about ") != std::string::npos;
    EXPECT_TRUE(timed_out || too_slow) << log;
    EXPECT_GT(w.residentKiB(), 0);
    EXPECT_GE(waitForColour(w, {0.2f, 0.4f, 0.6f}, 20.0), 0.0) << "the last good program stopped drawing\n" << w.readLog();
    writeFile(p.dir, "colour.glsl", ShaderProject::colourFile(0.1f, 0.8f, 0.2f));
    writeFile(p.dir, "solid.frag", ShaderProject::fragmentFile(""));
    EXPECT_GE(waitForColour(w, {0.1f, 0.8f, 0.2f}, 20.0), 0.0) << w.readLog();
    EXPECT_EQ(w.close(), 0);
    // The test frame runs on a context of its own (render/trial_worker.h): the window's frames never wait
    // behind it. In its own context it held a frame for 2 s (the fence) and the next for the rest of the
    // test frame, about 4 s here. The bound leaves room for a loaded machine; the figure (frames <= 100 ms)
    // is bench/runaway_bench.sh's.
    const double slowest = slowestFrameMs(w.readLog());
    EXPECT_GT(slowest, 0.0) << w.readLog();
    EXPECT_LT(slowest, 1000.0) << w.readLog();
}

TEST(HostileReload, ShaderFolderDeletedAndRecreatedIsWatchedAgain) {
    ShaderProject p("hostile_folder");
    PlaygroundWindow w({"--preset", p.preset, "--hide-ui"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    ASSERT_GE(waitForColour(w, {0.2f, 0.4f, 0.6f}), 0.0) << w.readLog();
    // The folder goes (as `rm -r`, or a `git checkout` of a branch without it) and comes back.
    const std::string saved = p.dir + ".saved";
    fs::remove_all(saved);
    fs::rename(p.dir, saved);
    settle(0.5);
    ASSERT_GT(w.residentKiB(), 0);
    fs::create_directories(p.dir);
    for (auto& e : fs::directory_iterator(saved)) fs::copy(e.path(), p.dir + "/" + e.path().filename().string());
    writeFile(p.dir, "colour.glsl", ShaderProject::colourFile(0.7f, 0.7f, 0.1f));
    EXPECT_GE(waitForColour(w, {0.7f, 0.7f, 0.1f}, 3.0), 0.0) << "the recreated folder was not seen\n" << w.readLog();
    // Saves after that are seen within a second.
    writeFile(p.dir, "colour.glsl", ShaderProject::colourFile(0.3f, 0.1f, 0.9f));
    EXPECT_GE(waitForColour(w, {0.3f, 0.1f, 0.9f}, 1.5), 0.0) << w.readLog();
    EXPECT_EQ(w.close(), 0);
}

TEST(HostileReload, BrokenModelFileOpensAndTheWindowStaysAlive) {
    const std::string raw = "/usr/share/assimp/models/RAW/WithColor.raw";
    if (!fs::exists(raw)) GTEST_SKIP() << "assimp-testmodels missing";
    std::string dir = scratchDir("live_reload/hostile_model");
    std::string preset = writeFile(dir, "raw.toml", "[mesh]\nsource = \"" + raw + "\"\n");
    PlaygroundWindow w({"--preset", preset, "--hide-ui"});
    settle(0.5);
    EXPECT_GT(w.residentKiB(), 0);
    ASSERT_TRUE(w.ok()) << w.readLog();
    EXPECT_EQ(w.close(), 0) << w.readLog();
}

}  // namespace
}  // namespace sp::test

namespace sp::test {
namespace {

TEST(HostileReload, StaleTemporariesBesideThePresetAreSweptAtStart) {
    ShaderProject p("hostile_stale");
    const std::string old_tmp = writeFile(p.dir, ".live.toml.tmp-Q1w2E3", "half a preset");
    const std::string fresh_tmp = writeFile(p.dir, ".live.toml.tmp-R4t5Y6", "a save in progress");
    fs::last_write_time(old_tmp, fs::file_time_type::clock::now() - std::chrono::minutes(3));
    PlaygroundWindow w({"--preset", p.preset, "--hide-ui"});
    ASSERT_TRUE(w.ok()) << w.readLog();
    EXPECT_FALSE(fs::exists(old_tmp));
    EXPECT_TRUE(fs::exists(fresh_tmp));
    EXPECT_EQ(w.close(), 0);
}

}  // namespace
}  // namespace sp::test

// Issue #24: the shader editor (E), live coding in front of a class.
namespace sp::test {
namespace {

// The colour at a point of the view left of the editor panel (which opens over the right half).
glm::vec3 leftOfTheEditor(PlaygroundWindow& w) {
    Image img = w.photograph();
    return img.empty() ? glm::vec3(-1) : img.at(560, 420);
}

double waitForColourAt(PlaygroundWindow& w, const glm::vec3& want, double limit) {
    const auto start = Clock::now();
    for (;;) {
        const double t = std::chrono::duration<double>(Clock::now() - start).count();
        if (near(leftOfTheEditor(w), want)) return t;
        if (t > limit) return -1.0;
        settle(0.05);
    }
}

TEST(ShaderEditor, TypedAndSavedItShowsAnErrorKeepsTheLastGoodPictureAndNothingIsLost) {
    ShaderProject p("editor");
    PlaygroundWindow w({"--preset", p.preset});
    ASSERT_TRUE(w.ok()) << w.readLog();
    ASSERT_GE(waitForColourAt(w, {0.2f, 0.4f, 0.6f}, 15.0), 0.0) << w.readLog();
    w.key("e");
    settle(0.5);
    // Into the text box (the panel's right half, below its tab and find rows), all of it replaced.
    w.click(900, 260);
    settle(0.3);
    w.hold("ctrl+a");
    const std::string red = "#version 330 core\nlayout(location = 0) out vec4 FragColor;\n"
                            "void main() { FragColor = vec4(0.9, 0.2, 0.1, 1.0); }\n";
    w.type(red);
    settle(0.3);
    w.hold("ctrl+s");
    EXPECT_GE(waitForColourAt(w, {0.9f, 0.2f, 0.1f}, 15.0), 0.0) << "the save did not show\n" << w.readLog();
    EXPECT_EQ(readText(p.frag), red) << "the file is what was typed";
    // A syntax error: marked with its line on the terminal as in the panel; the last good picture stays.
    w.hold("ctrl+a");
    w.type("#version 330 core\nlayout(location = 0) out vec4 FragColor;\nvoid main() { FragColor = nope; }\n");
    w.hold("ctrl+s");
    settle(1.5);
    EXPECT_NE(w.readLog().find("solid.frag:3: "), std::string::npos) << w.readLog();
    EXPECT_TRUE(near(leftOfTheEditor(w), {0.9f, 0.2f, 0.1f})) << "the last good program stopped drawing";
    // Typed, not saved, then Esc (ImGui alone would put the text back): closing asks about the edits.
    w.type("// still here\n");
    w.hold("Escape");
    settle(0.3);
    EXPECT_EQ(w.close(20.0, "d"), 0);
    EXPECT_NE(w.readLog().find("the shader editor's edits of solid.frag"), std::string::npos) << w.readLog();
    EXPECT_EQ(readText(p.frag).find("still here"), std::string::npos) << "discarded, not saved";
}

}  // namespace
}  // namespace sp::test
