// The rules between command-line options (cli/run_mode.h's resolve), called without starting the
// program: which kind of run each combination is, and the message of each one that is refused.
#include <string>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "cli/command_line.h"
#include "core/program_name.h"

namespace sp {
namespace {

CommandLine parsed(std::vector<std::string> args) {
    args.insert(args.begin(), "playground");
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    std::variant<CommandLine, int> r = parseCommandLine(int(argv.size()), argv.data());
    EXPECT_TRUE(std::holds_alternative<CommandLine>(r)) << "exit " << std::get<int>(r);
    return std::holds_alternative<CommandLine>(r) ? std::get<CommandLine>(r) : CommandLine{};
}

RunKind kindOf(const std::vector<std::string>& args) {
    const std::variant<RunMode, UsageError> r = resolve(parsed(args));
    EXPECT_TRUE(std::holds_alternative<RunMode>(r)) << std::get<UsageError>(r).message;
    return std::holds_alternative<RunMode>(r) ? std::get<RunMode>(r).kind : RunKind::Version;
}

// The refusal's message as "playground: ...": whatever the name the tests run as, messages start with it.
std::string refusal(const std::vector<std::string>& args) {
    const std::variant<RunMode, UsageError> r = resolve(parsed(args));
    if (!std::holds_alternative<UsageError>(r)) return "accepted";
    const std::string& m = std::get<UsageError>(r).message;
    return m.rfind(programPrefix(), 0) == 0 ? "playground: " + m.substr(programPrefix().size()) : "no program name: " + m;
}

TEST(RunMode, EachCombinationIsOneKindOfRun) {
    EXPECT_EQ(kindOf({}), RunKind::Window);
    EXPECT_EQ(kindOf({"--preset", "a.toml", "--hide-ui"}), RunKind::Window);
    EXPECT_EQ(kindOf({"--version"}), RunKind::Version);
    EXPECT_EQ(kindOf({"--version", "--headless", "--all", "x"}), RunKind::Version);  // --version wins
    EXPECT_EQ(kindOf({"--merge-reports", "a.json", "b.json"}), RunKind::MergeReports);
    EXPECT_EQ(kindOf({"--print-preset-reference"}), RunKind::PresetReference);
    EXPECT_EQ(kindOf({"--gl-info"}), RunKind::GlInfo);
    EXPECT_EQ(kindOf({"--grade", "students", "--reference", "lab.toml"}), RunKind::Grade);
    EXPECT_EQ(kindOf({"--headless", "--preset", "a.toml", "--out", "a.png"}), RunKind::Single);
    EXPECT_EQ(kindOf({"--headless", "--preset", "a.toml", "--compare", "ref.png"}), RunKind::Single);
    EXPECT_EQ(kindOf({"--headless", "--preset", "a.toml", "--save-preset", "b.toml"}), RunKind::Single);
    EXPECT_EQ(kindOf({"--headless", "--preset", "a.toml", "--video", "a.mp4"}), RunKind::Single);
    // --probe and --mesh-info imply --headless.
    EXPECT_EQ(kindOf({"--preset", "a.toml", "--probe", "3,4"}), RunKind::Inspect);
    EXPECT_EQ(kindOf({"--mesh-info", "model.obj"}), RunKind::Inspect);
    EXPECT_EQ(kindOf({"--mesh-info", "--preset", "a.toml"}), RunKind::Inspect);
}

// The one rule for a batch: --all, --list, several --preset, or one preset with a batch's options.
TEST(RunMode, ABatchIsDecidedInOnePlace) {
    EXPECT_EQ(kindOf({"--headless", "--all", "presets", "--out-dir", "out"}), RunKind::Batch);
    EXPECT_EQ(kindOf({"--headless", "--list", "l.txt", "--report", "r.json"}), RunKind::Batch);
    EXPECT_EQ(kindOf({"--headless", "--preset", "a.toml", "--preset", "b.toml", "--out-dir", "o"}), RunKind::Batch);
    EXPECT_EQ(kindOf({"--headless", "--preset", "a.toml", "--out-dir", "o"}), RunKind::Batch);      // a batch of one
    EXPECT_EQ(kindOf({"--headless", "--preset", "a.toml", "--compare-dir", "r"}), RunKind::Batch);
    EXPECT_EQ(kindOf({"--headless", "--all", "p", "--shard", "1/2", "--report", "r.json"}), RunKind::Batch);
    HeadlessOptions one;
    one.presets = {"a.toml"};
    EXPECT_FALSE(isBatch(one));
    one.shard = Shard{1, 2};
    EXPECT_TRUE(isBatch(one));
}

TEST(RunMode, RefusedCombinationsSayWhatIsMissing) {
    EXPECT_EQ(refusal({"--preset", "a.toml", "--out", "a.png"}),
              "playground: --out, --save-preset, --all, --list, --out-dir, --compare, --report, --video and --frame need "
              "--headless");
    EXPECT_EQ(refusal({"--headless", "--all", "p", "--out", "a.png"}),
              "playground: --out names one image; a batch writes into --out-dir DIR");
    EXPECT_NE(refusal({"--headless", "--all", "p", "--compare", "r.png", "--out-dir", "o"}).find("not a batch"),
              std::string::npos);
    EXPECT_EQ(refusal({"--headless", "--all", "p"}).rfind("playground: --headless needs either --preset FILE", 0), 0u);
    EXPECT_EQ(refusal({"--headless", "--preset", "a.toml"}).rfind("playground: --headless needs either", 0), 0u);
    EXPECT_EQ(refusal({"--headless", "--preset", "a.toml", "--out", "a.png", "--diff", "d.png"}),
              "playground: --diff needs --compare REF.png (or --compare-dir DIR): it shows what differs from the reference");
    EXPECT_NE(refusal({"--headless", "--preset", "a.toml", "--out", "a.png", "--update-references"}).find("--update-references needs"),
              std::string::npos);
    EXPECT_EQ(refusal({"--all", "p", "--probe", "1,1"}), "playground: --probe needs --preset FILE (one preset, not --all)");
    EXPECT_EQ(refusal({"--preset", "a.toml", "--split", "shading.model=flat"}),
              "playground: --split needs --headless and one --preset FILE (not --all, not --probe)");
    EXPECT_EQ(refusal({"--mesh-info"}), "playground: --mesh-info needs --preset FILE or a model file: --mesh-info model.obj");
    EXPECT_EQ(refusal({"--grade", "students"}),
              "playground: --grade STUDENTS_DIR needs --reference PRESET.toml (or a rubric), and the other way round");
    EXPECT_EQ(refusal({"--headless", "--all", "p", "--shard", "3/2", "--report", "r.json"}),
              "playground: --shard 3/2: expected I/N with 0 <= I <= N <= 100000 (at most 100,000 shards), such as --shard 2/8");
    EXPECT_NE(refusal({"--headless", "--all", "p", "--shard", "1/100001"}).find("at most 100,000 shards"), std::string::npos);
    EXPECT_EQ(refusal({"--preset", "a.toml", "--probe", "3;4"}),
              "playground: --probe 3;4: expected X,Y in pixels, such as --probe 320,240");
    EXPECT_EQ(refusal({"--model-memory-limit", "1M"}), "playground: --model-memory-limit 1M: at least 16M");
    EXPECT_NE(refusal({"--set", "nokey"}), "accepted");
}

// What a run is given comes from the options: the window's, the grader's and the thresholds.
TEST(RunMode, TheOptionsReachTheRun) {
    const std::variant<RunMode, UsageError> w =
        resolve(parsed({"--preset", "a.toml", "--no-vsync", "--frames", "3", "--ui-scale", "2", "--set", "fog.enabled=true"}));
    ASSERT_TRUE(std::holds_alternative<RunMode>(w));
    const WindowAppOptions& win = std::get<RunMode>(w).window;
    EXPECT_EQ(win.preset, "a.toml");
    EXPECT_FALSE(win.vsync);
    EXPECT_EQ(win.frames, 3);
    EXPECT_FLOAT_EQ(win.ui_scale, 2.0f);
    ASSERT_EQ(win.overrides.size(), 1u);

    const std::variant<RunMode, UsageError> g = resolve(parsed({"--grade", "s", "--reference", "r.toml", "--fail", "5"}));
    ASSERT_TRUE(std::holds_alternative<RunMode>(g));
    EXPECT_EQ(std::get<RunMode>(g).grade.out_dir, "grades");
    EXPECT_DOUBLE_EQ(std::get<RunMode>(g).grade.timeout_seconds, 20.0);  // the grader's own default
    EXPECT_DOUBLE_EQ(std::get<RunMode>(g).grade.thresholds.fail, 5.0);
    const std::variant<RunMode, UsageError> g2 = resolve(parsed({"--grade", "s", "--reference", "r.toml", "--timeout", "4"}));
    EXPECT_DOUBLE_EQ(std::get<RunMode>(g2).grade.timeout_seconds, 4.0);

    const std::variant<RunMode, UsageError> h =
        resolve(parsed({"--headless", "--preset", "a.toml", "--compare", "r.png", "--warn", "1", "--split-mode", "side-by-side",
                        "--split", "fog.enabled=true"}));
    ASSERT_TRUE(std::holds_alternative<RunMode>(h)) << std::get<UsageError>(h).message;
    EXPECT_DOUBLE_EQ(std::get<RunMode>(h).headless.thresholds.warnThreshold(), 1.0);
    EXPECT_TRUE(std::get<RunMode>(h).headless.side_by_side);
}

}  // namespace
}  // namespace sp
