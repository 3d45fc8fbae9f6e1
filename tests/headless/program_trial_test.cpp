// The window's watchdog with its trials pending (render/trial_worker.h, ProgramCache::settleTrials):
// a rebuilt program draws only once its verdict passes, a rejection keeps the last good program and
// names the file, a verdict on text rebuilt since counts for nothing; the worker, in a context of its
// own, rejects a program that loops and does not charge the next program with that loop's time.
#include <chrono>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "platform/egl_context.h"
#include "render/program_cache.h"
#include "render/trial_worker.h"

namespace sp {
namespace {

namespace fs = std::filesystem;

struct TrialFixture : ::testing::Test {
    EglContext context;
    std::string dir = [] {
        std::string d = std::string(SP_TEST_OUTPUT_DIR) + "/program_trial/" +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name();
        fs::remove_all(d);
        fs::create_directories(d);
        return d;
    }();
    std::string vert = dir + "/t.vert", frag = dir + "/t.frag";
    ProgramCache cache{std::string(SP_SOURCE_DIR) + "/shaders"};
    ProgramVariant variant;
    uint64_t next_id = 0;
    std::vector<ProgramCache::TrialStart::State> asked;  // what each build's trial was told

    TrialFixture() {
        writeVertex("");
        writeFragment("vec4(1.0, 0.0, 0.0, 1.0)");
        variant.kind = ProgramKind::Custom;
        variant.vertex_path = vert;
        variant.fragment_path = frag;
        // As the renderer does: a variant's first program is waited for (here: passes), later ones pend.
        cache.setTrial([this](const ProgramCache::TrialInput& in) {
            ProgramCache::TrialStart s;
            if (in.has_last_good) s = {ProgramCache::TrialStart::Pending, {}, ++next_id};
            asked.push_back(s.state);
            return s;
        });
    }
    void writeVertex(const std::string& extra) {
        std::ofstream(vert) << "#version 330 core\nlayout(location = 0) in vec3 position;\n"
                               "void main() { gl_Position = vec4(position" << extra << ", 1.0); }\n";
    }
    void writeFragment(const std::string& colour) {
        std::ofstream(frag) << "#version 330 core\nlayout(location = 0) out vec4 FragColor;\n"
                               "void main() { FragColor = " << colour << "; }\n";
    }
    const CachedProgram* drawn() { return cache.find(variant.key()); }
};

TEST_F(TrialFixture, ARebuiltProgramDrawsOnlyOnceItsVerdictPasses) {
    const CachedProgram* first = cache.get(variant);
    ASSERT_NE(first, nullptr);
    EXPECT_FALSE(cache.trialsPending());
    writeFragment("vec4(0.0, 1.0, 0.0, 1.0)");
    ASSERT_EQ(cache.rebuildUsing({frag}), 1);
    EXPECT_TRUE(cache.trialsPending());
    EXPECT_EQ(drawn(), first) << "the last good program draws while the new one is tried";
    EXPECT_EQ(cache.settleTrials({{next_id, std::nullopt}}), 1);
    EXPECT_FALSE(cache.trialsPending());
    EXPECT_NE(drawn(), nullptr);
    EXPECT_NE(drawn(), first);
    std::vector<gl::Diagnostic> errors;
    cache.get(variant, &errors);
    EXPECT_TRUE(errors.empty());
}

TEST_F(TrialFixture, ARejectedProgramLeavesTheLastGoodOneAndNamesItsFile) {
    const CachedProgram* first = cache.get(variant);
    writeFragment("vec4(0.0, 0.0, 1.0, 1.0)");
    cache.rebuildUsing({frag});
    EXPECT_EQ(cache.settleTrials({{next_id, std::string("program rejected: it loops")}}), 1);
    EXPECT_EQ(drawn(), first);
    std::vector<gl::Diagnostic> errors;
    cache.get(variant, &errors);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0].file, frag);
    EXPECT_EQ(errors[0].message, "program rejected: it loops");
}

TEST_F(TrialFixture, AVerdictOnTextRebuiltSinceCountsForNothing) {
    const CachedProgram* first = cache.get(variant);
    writeFragment("vec4(0.5, 0.0, 0.0, 1.0)");
    cache.rebuildUsing({frag});
    const uint64_t stale = next_id;
    writeFragment("vec4(0.0, 0.5, 0.0, 1.0)");
    cache.rebuildUsing({frag});
    EXPECT_EQ(cache.settleTrials({{stale, std::nullopt}}), 0);
    EXPECT_EQ(drawn(), first);
    EXPECT_TRUE(cache.trialsPending());
    EXPECT_EQ(cache.settleTrials({{next_id, std::nullopt}}), 1);
    EXPECT_NE(drawn(), first);
    // A failed build drops the candidate: its verdict, when it comes, is for text that is gone.
    writeFragment("vec4(0.0, 0.0, 0.5, 1.0)");
    cache.rebuildUsing({frag});
    writeFragment("nope");
    cache.rebuildUsing({frag});
    EXPECT_FALSE(cache.trialsPending());
    EXPECT_EQ(cache.settleTrials({{next_id, std::nullopt}}), 0);
}

TEST_F(TrialFixture, OnlyACandidateWithTheLastGoodVertexStageIsWarmedUpAndOnce) {
    cache.get(variant);
    writeFragment("vec4(0.25, 0.0, 0.0, 1.0)");
    cache.rebuildUsing({frag});
    EXPECT_NE(cache.warmUpCandidate(variant.key()), nullptr) << "the vertex stage is the one drawing now";
    EXPECT_EQ(cache.warmUpCandidate(variant.key()), nullptr) << "once";
    cache.settleTrials({{next_id, std::nullopt}});
    EXPECT_EQ(cache.warmUpCandidate(variant.key()), nullptr) << "nothing on trial";
    writeVertex(" * 0.5");
    cache.rebuildUsing({vert});
    ASSERT_TRUE(cache.trialsPending());
    EXPECT_EQ(cache.warmUpCandidate(variant.key()), nullptr) << "a new vertex stage runs in the trial only";
}

// A loop llvmpipe runs 65,535 times a fragment, 32 statements a turn: far past the 2 s limit at 64x64.
std::string runawayFragment() {
    std::string loop = "#version 330 core\nlayout(location = 0) out vec4 FragColor;\nvoid main() {\n"
                       "float x = gl_FragCoord.x;\nwhile (true) {\n";
    for (int i = 0; i < 32; ++i) loop += "  x = fract(x * 1." + std::to_string(10 + i) + " + 0.1);\n";
    return loop + "  if (x > 2.0) break;\n}\nFragColor = vec4(vec3(x), 1.0);\n}\n";
}

TrialRequest requestFor(uint64_t id, const std::string& vertex, const std::string& fragment) {
    TrialRequest r;
    r.id = id;
    r.key = "k" + std::to_string(id);
    r.stages = {{GL_VERTEX_SHADER, ShaderSource{vertex, {"t.vert"}, {}}},
                {GL_FRAGMENT_SHADER, ShaderSource{fragment, {"t.frag"}, {}}}};
    r.name = "trial";
    r.scene.objects.resize(1);
    r.scene.objects[0].mesh.source = "quad";
    r.frame_pixels = 1280.0 * 720.0;
    return r;
}

TEST(TrialWorker, RejectsALoopingProgramAndTriesTheNextOneAfterItsLoopEnds) {
    EglContext context;
    TrialWorker worker(makeWorkerContext, 2.0, {});
    std::string why;
    ASSERT_TRUE(worker.usable(&why)) << why;
    const std::string vertex = "#version 330 core\nlayout(location = 0) in vec3 position;\n"
                               "uniform mat4 model, view, projection;\n"
                               "void main() { gl_Position = projection * view * model * vec4(position, 1.0); }\n";
    worker.submit(requestFor(1, vertex, "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n"));
    std::optional<TrialVerdict> ok = worker.wait(1, 10.0);
    ASSERT_TRUE(ok.has_value());
    EXPECT_FALSE(ok->rejection.has_value()) << *ok->rejection;

    const auto start = std::chrono::steady_clock::now();
    worker.submit(requestFor(2, vertex, runawayFragment()));
    worker.submit(requestFor(3, vertex, "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(0.5); }\n"));
    std::optional<TrialVerdict> loop = worker.wait(2, 30.0);
    ASSERT_TRUE(loop.has_value());
    ASSERT_TRUE(loop->rejection.has_value());
    EXPECT_NE(loop->rejection->find("program rejected: "), std::string::npos) << *loop->rejection;
    EXPECT_GE(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0)
        << "the verdict came before the loop had run for a while";
    // The next program waits for the loop's test frame to end, and then passes on its own time.
    std::optional<TrialVerdict> next = worker.wait(3, 120.0);
    ASSERT_TRUE(next.has_value());
    EXPECT_FALSE(next->rejection.has_value()) << *next->rejection;
}

}  // namespace
}  // namespace sp
