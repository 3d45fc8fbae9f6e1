// The grader (--grade, headless/grader.h): scores, rubrics, and the sandbox students cannot get out of
// (issue #23): names that would collide or reach the grader's files, links, FIFOs, the teacher's
// folder, empty and black renders, zips with __MACOSX, file modes.
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "batch/json.h"
#include "test_support.h"
#include "tool_dir.h"

namespace sp::test {
namespace {

namespace fs = std::filesystem;
using Tool = ToolDir;

// A student's copy of the shipped custom shader, changed by `edit`.
void student(const std::string& dir, const std::string& name, const std::string& from, const std::string& to) {
    fs::create_directories(dir + "/" + name);
    fs::copy_file(sourceDir() + "/presets/custom/wave.vert", dir + "/" + name + "/wave.vert",
                  fs::copy_options::overwrite_existing);
    std::string frag = readText(sourceDir() + "/presets/custom/wave.frag");
    if (!from.empty()) {
        const size_t at = frag.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        frag.replace(at, from.size(), to);
    }
    writeFile(dir + "/" + name, "wave.frag", frag);
}

TEST(Grade, GoodWrongBrokenLoopingAndEmptySubmissions) {
    Tool t("grade");
    const std::string subs = t.path("subs");
    student(subs, "good", "", "");
    student(subs, "wrong", "mix(vec3(0.9), tint, band)", "mix(vec3(0.1), tint, band)");
    student(subs, "broken", "float band =", "float band = undeclared_name +");
    std::string loop = "float x = gl_FragCoord.x;\nwhile (true) {\n";
    for (int i = 0; i < 64; ++i) loop += "  x = fract(x * 1." + std::to_string(10 + i) + " + 0.1);\n";
    loop += "  if (x > 2.0) break;\n}\n";
    student(subs, "looping", "    FragColor = vec4(phongIllumination(v_world_position, n, c_o), 1.0);",
            loop + "    FragColor = vec4(phongIllumination(v_world_position, n, c_o) + x, 1.0);");
    fs::create_directories(subs + "/empty");
    writeFile(subs + "/empty", "notes.txt", "nothing here");
    MeasuredRun r = runPlaygroundMeasured({"--grade", subs, "--reference", sourceDir() + "/presets/custom_shader.toml",
                                           "--out-dir", t.path("grades"), "--width", "96", "--height", "54", "--timeout",
                                           "3", "--report", t.path("grades.xml")},
                                          240);
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    auto score = [&](const std::string& who) {
        const json::Json v = readJson(t.path("grades/" + who + "/results.json"));
        EXPECT_EQ(v.at("tests").size(), 1u);
        EXPECT_EQ(v.at("tests")[0].at("max_score").get<double>(), 100);
        return v.at("score").get<double>();
    };
    EXPECT_EQ(score("good"), 100);
    const double wrong = score("wrong");
    EXPECT_GT(wrong, 5);
    EXPECT_LT(wrong, 99);
    EXPECT_EQ(score("broken"), 0);
    EXPECT_EQ(score("looping"), 0);
    EXPECT_EQ(score("empty"), 0);
    const json::Json broken = readJson(t.path("grades/broken/results.json"));
    EXPECT_NE(broken.at("tests")[0].at("output").get<std::string>().find("undeclared_name"), std::string::npos);
    const json::Json looping = readJson(t.path("grades/looping/results.json"));
    EXPECT_NE(looping.at("tests")[0].at("output").get<std::string>().find("did not finish in 3 s"), std::string::npos);
    EXPECT_TRUE(fs::exists(t.path("grades/wrong/custom_shader.diff.png")));
    const std::string csv = readText(t.path("grades/grades.csv"));
    EXPECT_NE(csv.find("good,100,100"), std::string::npos) << csv;
    EXPECT_EQ(countOccurrences(readText(t.path("grades.xml")), "<testcase "), 5);
}

// A student's file named as one of the playground's shaders replaces it: here lighting.glsl, the
// Phong model itself, with a weaker highlight, a correct copy, and one that does not compile.
TEST(Grade, AStudentsBuiltinShaderReplacesTheShippedOne) {
    Tool t("grade_builtin");
    const std::string lighting = readText(sourceDir() + "/shaders/lighting.glsl");
    auto submit = [&](const std::string& who, const std::string& from, const std::string& to) {
        std::string text = lighting;
        if (!from.empty()) {
            const size_t at = text.find(from);
            ASSERT_NE(at, std::string::npos) << from;
            text.replace(at, from.size(), to);
        }
        fs::create_directories(t.path("subs/" + who));
        writeFile(t.path("subs/" + who), "lighting.glsl", text);
    };
    submit("same", "", "");
    submit("weak", "t.specular += alpha_s * pow", "t.specular += 0.2 * alpha_s * pow");
    submit("typo", "vec3 u_v = normalize(", "vec3 u_v = normalise(");
    MeasuredRun r = runPlaygroundMeasured({"--grade", t.path("subs"), "--reference", sourceDir() + "/presets/default.toml",
                                           "--out-dir", t.path("grades"), "--width", "160", "--height", "90"},
                                          120);
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    auto score = [&](const std::string& who) { return readJson(t.path("grades/" + who + "/results.json")).at("score").get<double>(); };
    EXPECT_EQ(score("same"), 100);
    EXPECT_LT(score("weak"), 100);
    EXPECT_GT(score("weak"), 50);
    EXPECT_EQ(score("typo"), 0);
    EXPECT_NE(r.out.find("3 graded, mean "), std::string::npos) << r.out;
}

TEST(Grade, ARubricWeighsSeveralPresets) {
    Tool t("rubric");
    const std::string subs = t.path("subs");
    student(subs, "alice", "", "");
    writeFile(t.dir, "rubric.toml",
              "[[tests]]\nname = \"stripes\"\npreset = \"" + sourceDir() + "/presets/custom_shader.toml\"\nweight = 30\n"
              "[[tests]]\nname = \"few stripes\"\npreset = \"" + t.preset("few.toml",
                  "[shading]\nmodel = \"custom\"\nvertex = \"" + sourceDir() + "/presets/custom/wave.vert\"\nfragment = \"" +
                  sourceDir() + "/presets/custom/wave.frag\"\n[uniforms]\nstripes = 3\n") + "\"\nweight = 70\n");
    MeasuredRun r = runPlaygroundMeasured({"--grade", subs, "--reference", t.path("rubric.toml"), "--out-dir",
                                           t.path("grades"), "--width", "64", "--height", "36", "--gradescope",
                                           t.path("results.json")},
                                          120);
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    const json::Json v = readJson(t.path("results.json"));
    EXPECT_EQ(v.at("score").get<double>(), 100);
    ASSERT_EQ(v.at("tests").size(), 2u);
    EXPECT_EQ(v.at("tests")[1].at("name").get<std::string>(), "few stripes");
    EXPECT_EQ(v.at("tests")[1].at("max_score").get<double>(), 70);
    // Two tests whose names differ only by a space and an underscore keep a reference each.
    writeFile(t.dir, "parts.toml",
              "[[tests]]\nname = \"part 1\"\npreset = \"" + sourceDir() + "/presets/custom_shader.toml\"\n"
              "[[tests]]\nname = \"part_1\"\npreset = \"" + t.path("few.toml") + "\"\n");
    MeasuredRun parts = runPlaygroundMeasured({"--grade", subs, "--reference", t.path("parts.toml"), "--out-dir",
                                               t.path("g3"), "--width", "64", "--height", "36"},
                                              120);
    ASSERT_EQ(parts.exit_code, 0) << parts.err << parts.out;
    EXPECT_TRUE(fs::exists(t.path("g3/_reference/part%201.png")));
    EXPECT_TRUE(fs::exists(t.path("g3/_reference/part_1.png")));
    EXPECT_EQ(readJson(t.path("g3/alice/results.json")).at("score").get<double>(), 200);
    // A rubric with a mistake names its line.
    writeFile(t.dir, "bad.toml", "[[tests]]\npreset = \"x.toml\"\nweight = -2\n");
    MeasuredRun bad = runPlaygroundMeasured({"--grade", subs, "--reference", t.path("bad.toml"), "--out-dir", t.path("g2")}, 60);
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_NE(bad.err.find("bad.toml:3: tests.0.weight"), std::string::npos) << bad.err;
}


std::string wavePreset() { return sourceDir() + "/presets/custom_shader.toml"; }

MeasuredRun grade(const Tool& t, const std::string& subs, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {"--grade", subs, "--reference", wavePreset(), "--out-dir", t.path("grades"),
                                     "--width", "96", "--height", "54", "--timeout", "5", "--report", t.path("grades.json")};
    args.insert(args.end(), extra.begin(), extra.end());
    return runPlaygroundMeasured(args, 240);
}

// Folder names a class really has, and ones chosen to collide or to reach the grader's own files: each
// gets a folder of its own, none touches grades.csv or _reference/, and each keeps its name in results.
TEST(Grade, EveryNameGetsItsOwnFolderAndNoneReachesTheGradersFiles) {
    Tool t("grade_names");
    const std::string subs = t.path("subs");
    const std::vector<std::string> names = {"good", "_reference", "grades.csv", "Zo\xc3\xab", "Zo\xc3\xa9", "a b", "a_b",
                                            "q\"uo\\te\tx", "lat\xe9", "results.json"};
    for (const std::string& n : names) student(subs, n, "", "");
    // One student who draws wrongly: had it been written over _reference/, the correct ones would lose.
    student(subs, "_reference.png", "mix(vec3(0.9), tint, band)", "mix(vec3(0.1), tint, band)");
    MeasuredRun r = grade(t, subs);
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    std::set<std::string> folders;
    for (const auto& e : fs::directory_iterator(t.path("grades"))) folders.insert(e.path().filename().string());
    EXPECT_EQ(folders.size(), names.size() + 1 + 2) << "a folder per student, _reference/ and grades.csv";
    EXPECT_TRUE(fs::is_regular_file(t.path("grades/grades.csv")));
    EXPECT_TRUE(fs::is_regular_file(t.path("grades/_reference/custom_shader.png")));
    const std::string csv = readText(t.path("grades/grades.csv"));
    EXPECT_EQ(csv.rfind("student,score,max_score,folder\n", 0), 0u) << csv;
    std::set<std::string> seen;
    for (const auto& e : fs::directory_iterator(t.path("grades"))) {
        if (!fs::exists(e.path() / "results.json")) continue;
        const json::Json v = readJson((e.path() / "results.json").string());
        const std::string who = v.at("extra_data").at("student").get<std::string>();
        EXPECT_EQ(v.at("extra_data").at("folder").get<std::string>(), e.path().filename().string());
        seen.insert(who);
        if (who == "_reference.png") EXPECT_LT(v.at("score").get<double>(), 90.0);
        else EXPECT_EQ(v.at("score").get<double>(), 100.0) << who;
    }
    EXPECT_EQ(seen.size(), names.size() + 1);
    EXPECT_TRUE(seen.count("Zo\xc3\xab") && seen.count("Zo\xc3\xa9") && seen.count("a b") && seen.count("a_b"));
    EXPECT_TRUE(seen.count("lat\xef\xbf\xbd")) << "a Latin-1 byte is U+FFFD in JSON; the folder name keeps it";
    // The class report parses as strict JSON and names every student.
    EXPECT_EQ(readJson(t.path("grades.json")).at("results").size(), names.size() + 1);
}

// Links are not followed, a FIFO does not block, the teacher's folder is not an include root, and an
// absolute shader path in the reference does not hand a submission the teacher's file.
TEST(Grade, LinksFifosAndTheTeachersFilesStayOutOfTheSubmission) {
    Tool t("grade_escape");
    const std::string teacher = t.path("teacher");
    fs::create_directories(teacher);
    fs::copy_file(sourceDir() + "/presets/custom/wave.vert", teacher + "/wave.vert");
    fs::copy_file(sourceDir() + "/presets/custom/wave.frag", teacher + "/wave.frag");
    writeFile(teacher, "NOTES_private.txt", "SECRET-ANSWER-LINE\n");
    const std::string preset = writeFile(teacher, "wave.toml",
                                         "[shading]\nmodel = \"custom\"\nvertex = \"" + teacher + "/wave.vert\"\n"
                                         "fragment = \"" + teacher + "/wave.frag\"\n");
    const std::string subs = t.path("subs");
    student(subs, "good", "", "");
    fs::create_directories(subs + "/linked");
    fs::create_symlink(teacher + "/wave.frag", subs + "/linked/wave.frag");
    fs::create_directories(subs + "/secret");
    fs::create_symlink(teacher + "/NOTES_private.txt", subs + "/secret/wave.frag");
    student(subs, "includer", "float band =", "\n#include \"NOTES_private.txt\"\nfloat band =");
    fs::create_directories(subs + "/fifo");
    ASSERT_EQ(::mkfifo((subs + "/fifo/wave.frag").c_str(), 0644), 0);
    fs::create_directories(subs + "/empty");
    writeFile(subs + "/empty", "notes.txt", "nothing");
    fs::create_directory_symlink(subs + "/good", subs + "/linked_folder");
    MeasuredRun r = runPlaygroundMeasured({"--grade", subs, "--reference", preset, "--out-dir", t.path("grades"), "--width",
                                           "96", "--height", "54", "--timeout", "5"},
                                          240);
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    EXPECT_FALSE(r.killed) << "a FIFO must not block the copy";
    auto result = [&](const std::string& who) { return readJson(t.path("grades/" + who + "/results.json")); };
    auto output = [&](const std::string& who) { return result(who).at("tests")[0].at("output").get<std::string>(); };
    EXPECT_EQ(result("good").at("score").get<double>(), 100);
    for (const char* who : {"linked", "secret", "includer", "fifo", "empty"})
        EXPECT_EQ(result(who).at("score").get<double>(), 0) << who << ": " << output(who);
    EXPECT_NE(output("linked").find("symbolic link"), std::string::npos) << output("linked");
    EXPECT_NE(output("fifo").find("FIFO"), std::string::npos) << output("fifo");
    for (const auto& e : fs::recursive_directory_iterator(t.path("grades")))
        if (e.is_regular_file()) {
            EXPECT_EQ(readText(e.path().string()).find("SECRET-ANSWER"), std::string::npos) << e.path();
        }
    EXPECT_EQ(r.out.find("SECRET-ANSWER"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(t.path("grades/linked_folder"))) << "a link to a folder is not a submission";
    EXPECT_NE(r.out.find("6 graded"), std::string::npos) << r.out;
}

// The score counts the pixels the reference or the render covers: nothing drawn, or black, is 0,
// however much of the frame is background; a small slip costs a little.
TEST(Grade, AnEmptyOrBlackRenderScoresZeroAndASlipALittle) {
    Tool t("grade_coverage");
    const std::string subs = t.path("subs");
    const std::string last = "    FragColor = vec4(phongIllumination(v_world_position, n, c_o), 1.0);";
    student(subs, "discard", last, "    discard;");
    student(subs, "black", last, "    FragColor = vec4(0.0, 0.0, 0.0, 1.0);");
    student(subs, "slip", last, "    FragColor = vec4(phongIllumination(v_world_position, n, c_o) * 0.97, 1.0);");
    MeasuredRun r = grade(t, subs);
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    auto score = [&](const std::string& who) { return readJson(t.path("grades/" + who + "/results.json")).at("score").get<double>(); };
    EXPECT_EQ(score("discard"), 0);
    EXPECT_LT(score("black"), 1.0);
    EXPECT_GT(score("slip"), 40);  // 3% darker: 62% of the covered pixels within 3/255
    EXPECT_LT(score("slip"), 100);
}

// A Gradescope zip of one folder beside __MACOSX grades that folder; files keep the mode they had and
// new ones get the user's umask.
TEST(Grade, AZipsOneFolderIsTheSubmissionAndFileModesAreKept) {
    Tool t("grade_zip");
    const std::string sub = t.path("submission");
    student(sub, "my_work", "", "");
    fs::create_directories(sub + "/__MACOSX/my_work");
    writeFile(sub + "/__MACOSX/my_work", "._wave.frag", "\x00\x05\x16\x07 not a shader");
    writeFile(sub + "/__MACOSX/my_work", "wave.frag", "not a shader");
    fs::create_directories(t.path("grades"));
    writeFile(t.path("grades"), "grades.csv", "kept private\n");
    ::chmod(t.path("grades/grades.csv").c_str(), 0600);
    const mode_t old = ::umask(027);
    MeasuredRun r = grade(t, sub, {"--gradescope", t.path("results.json")});
    ::umask(old);
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    EXPECT_EQ(readJson(t.path("results.json")).at("score").get<double>(), 100) << readText(t.path("results.json"));
    struct stat st {};
    ASSERT_EQ(::stat(t.path("grades/grades.csv").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
    ASSERT_EQ(::stat(t.path("results.json").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0640u) << "0666 less the umask 027";
}

}  // namespace
}  // namespace sp::test
