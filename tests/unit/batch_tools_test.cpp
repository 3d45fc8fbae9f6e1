// The headless test tool's bookkeeping without GL: image comparison and the
// difference image, reports, the JSON reader, shards, frame patterns, the
// option suggestion and the animation tracks.
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "batch/batch_report.h"
#include "batch/image_compare.h"
#include "batch/job_list.h"
#include "batch/json.h"
#include "core/utf8.h"
#include "cli/option_suggestion.h"
#include "headless/output_files.h"
#include "scene/animation.h"

namespace sp {
namespace {

RgbImage flat(int w, int h, uint8_t v) { return RgbImage{w, h, std::vector<uint8_t>(size_t(w) * size_t(h) * 3, v)}; }

TEST(ImageCompare, IdenticalImagesPassWithZeroDifference) {
    const CompareResult r = compareImages(flat(8, 4, 100), flat(8, 4, 100), CompareThresholds{});
    EXPECT_EQ(r.verdict, CompareVerdict::Pass);
    EXPECT_EQ(r.max_diff, 0);
    EXPECT_EQ(r.failing, 0);
    EXPECT_EQ(r.worst_x, -1);
    EXPECT_DOUBLE_EQ(shareWithin(r), 1.0);
}

TEST(ImageCompare, APixelFailsWhenAChannelDiffersByMoreThanT) {
    RgbImage ref = flat(10, 10, 100), img = ref;
    img.rgb[(3 * 10 + 7) * 3 + 1] = 104;  // (7, 3): green +4
    img.rgb[(5 * 10 + 2) * 3 + 0] = 103;  // (2, 5): red +3, not over T = 3
    CompareThresholds t;  // fail 3, 0%
    CompareResult r = compareImages(img, ref, t);
    EXPECT_EQ(r.verdict, CompareVerdict::Fail);
    EXPECT_EQ(r.failing, 1);
    EXPECT_EQ(r.max_diff, 4);
    EXPECT_EQ(r.worst_x, 7);
    EXPECT_EQ(r.worst_y, 3);
    EXPECT_NEAR(r.mean_diff, 7.0 / 300.0, 1e-12);
    EXPECT_DOUBLE_EQ(r.failingPercent(), 1.0);
    // 1% of the pixels fail: allowed with --fail-percent 1, not with 0.99.
    t.fail_percent = 1.0;
    EXPECT_TRUE(compareImages(img, ref, t).passed());
    t.fail_percent = 0.99;
    EXPECT_FALSE(compareImages(img, ref, t).passed());
    // A warning threshold under the failing one: passes, with a warning.
    t = CompareThresholds{};
    t.fail = 10;
    t.warn = 2;
    r = compareImages(img, ref, t);
    EXPECT_EQ(r.verdict, CompareVerdict::Warn);
    EXPECT_EQ(r.warning, 2);
    EXPECT_TRUE(r.passed());
}

// The grade's share: covered = differs from the background by more than T; right = within T of the reference.
TEST(ImageCompare, TheCoveredShareCountsWhatTheReferenceOrTheRenderDraws) {
    const RgbImage background = flat(10, 1, 20);
    RgbImage reference = background;
    for (int x = 0; x < 4; ++x) reference.rgb[size_t(x) * 3] = 200;  // 4 pixels drawn
    // Nothing drawn (discard): the 4 covered pixels are all wrong.
    CoveredShare empty = coveredShare(background, reference, background, 3.0);
    EXPECT_EQ(empty.counted, 4);
    EXPECT_EQ(empty.right, 0);
    EXPECT_DOUBLE_EQ(empty.share(), 0.0);
    // Black everywhere over a grey background: all 10 covered by the render, none right.
    EXPECT_DOUBLE_EQ(coveredShare(flat(10, 1, 0), reference, background, 3.0).share(), 0.0);
    // The reference itself; then the same with 2 more pixels drawn outside it: 4 of 6.
    EXPECT_DOUBLE_EQ(coveredShare(reference, reference, background, 3.0).share(), 1.0);
    RgbImage over = reference;
    over.rgb[5 * 3] = over.rgb[6 * 3] = 90;
    const CoveredShare o = coveredShare(over, reference, background, 3.0);
    EXPECT_EQ(o.counted, 6);
    EXPECT_EQ(o.right, 4);
    EXPECT_EQ(o.reference_covered, 4);
    // Within T of the background is not covered: 3 is not over 3.
    RgbImage faint = background;
    faint.rgb[9 * 3] = 23;
    EXPECT_EQ(coveredShare(faint, background, background, 3.0).counted, 0);
    EXPECT_DOUBLE_EQ(coveredShare(faint, background, background, 3.0).share(), 1.0) << "nothing to grade: equal";
}

TEST(ImageCompare, ASizeMismatchIsItsOwnVerdict) {
    const CompareResult r = compareImages(flat(8, 4, 1), flat(4, 8, 1), CompareThresholds{});
    EXPECT_EQ(r.verdict, CompareVerdict::SizeMismatch);
    EXPECT_FALSE(r.passed());
    EXPECT_NE(describeComparison(r, CompareThresholds{}).find("8x4 but the reference is 4x8"), std::string::npos);
}

TEST(ImageCompare, TheDifferenceImageIsMidGreyAtTheThresholdOverAFadedRender) {
    RgbImage ref = flat(3, 1, 200), img = ref;
    img.rgb[3] = 203;  // pixel 1: d = 3 = T -> grey 0.5
    img.rgb[6] = 212;  // pixel 2: d = 12 > 2T -> white
    const RgbImage d = differenceImage(img, ref, 3.0);
    EXPECT_EQ(d.rgb[0], 50);  // identical: the render at a quarter, 200 / 4
    EXPECT_EQ(d.rgb[3], 128);
    EXPECT_EQ(d.rgb[4], 128);
    EXPECT_EQ(d.rgb[6], 255);
}

TEST(Json, ParsesNestedValuesWithoutRecursionAndWritesThemBack) {
    const json::Json v = json::parse(R"({"a": [1, 2.5, {"b": "x\"y\u00e9"}], "t": true, "n": null})");
    ASSERT_TRUE(v.is_object());
    ASSERT_TRUE(v.at("a").is_array());
    EXPECT_DOUBLE_EQ(v.at("a")[1].get<double>(), 2.5);
    EXPECT_EQ(v.at("a")[2].at("b").get<std::string>(), "x\"y\xc3\xa9");
    EXPECT_TRUE(v.at("t").get<bool>());
    EXPECT_EQ(json::write(v), R"({"a": [1, 2.5, {"b": "x\"yé"}], "t": true, "n": null})");
    EXPECT_EQ(json::write(json::parse(json::write(v))), json::write(v));
    EXPECT_THROW(json::parse("{\"a\": [1, 2}"), json::ParseError);
    EXPECT_THROW(json::parse("[1] x"), json::ParseError);
    // Deep nesting is refused at 64 levels, not a stack overflow.
    EXPECT_THROW(json::parse(std::string(100000, '[')), json::ParseError);
    EXPECT_NO_THROW(json::parse(std::string(60, '[') + std::string(60, ']')));
}

// What a strict reader refuses is refused here too, with the line and column.
TEST(Json, ReadingIsStrictAndSaysWhere) {
    auto error = [](const std::string& text) -> std::string {
        try {
            json::parse(text);
        } catch (const json::ParseError& e) {
            return e.what();
        }
        return "accepted";
    };
    EXPECT_EQ(error("{\"a\": 1,\n \"a\": 2}"), "line 2, column 4: the key \"a\" appears twice in one object");
    EXPECT_EQ(error("[\"\\q\"]").rfind("line 1, column ", 0), 0u) << error("[\"\\q\"]");
    EXPECT_NE(error("[01]"), "accepted");
    EXPECT_NE(error("[1.]"), "accepted");
    EXPECT_NE(error("[1e400]"), "accepted");                 // not a finite number
    EXPECT_NE(error("[\"caf\xe9\"]"), "accepted");            // Latin-1 is not UTF-8
    EXPECT_NE(error("[\"\xed\xa0\xbd\xed\xb8\x80\"]"), "accepted");  // CESU-8's surrogates are not UTF-8
    EXPECT_NE(error("{\"a\": 1} {}"), "accepted");
    EXPECT_EQ(error("{\n  \"x\": tru\n}").rfind("line 2, column ", 0), 0u) << error("{\n  \"x\": tru\n}");
    EXPECT_EQ(error(""), "line 1, column 1: syntax error while parsing value - unexpected end of input; expected '[', "
                         "'{', or a literal");
    // A UTF-8 byte order mark is skipped, as the JSON RFC allows a reader to.
    EXPECT_EQ(error("\xef\xbb\xbf{\"a\": 1}"), "accepted");
    // The same key in two objects is fine; so is a surrogate pair written as escapes.
    EXPECT_EQ(error("[{\"a\": 1}, {\"a\": 2}]"), "accepted");
    EXPECT_EQ(json::parse("[\"\\ud83d\\ude00\"]")[0].get<std::string>(), "\xf0\x9f\x98\x80");
}

// What the program writes, a strict reader takes back: invalid UTF-8 as U+FFFD, finite numbers only.
TEST(Json, WritingIsAlwaysValid) {
    const json::Json v = {{"latin1", "caf\xe9.toml"}, {"emoji", "\xf0\x9f\x98\x80"}, {"ctl", "a\tb\x01"},
                          {"inf", json::number(INFINITY)}, {"big", json::rounded(3e29, "%.6g")},
                          {"f", json::number(0.1f)}, {"one", json::number(1.0)}, {"v", json::vec3({0.25f, -2.0f, 1e-7f})}};
    const std::string text = json::write(v);
    const json::Json back = json::parse(text);
    EXPECT_EQ(back.at("latin1").get<std::string>(), "caf\xef\xbf\xbd.toml");
    EXPECT_EQ(back.at("emoji").get<std::string>(), "\xf0\x9f\x98\x80");
    EXPECT_EQ(back.at("ctl").get<std::string>(), "a\tb\x01");
    EXPECT_TRUE(back.at("inf").is_null());
    EXPECT_DOUBLE_EQ(back.at("big").get<double>(), 3e29);
    EXPECT_NE(text.find("\"f\": 0.1,"), std::string::npos) << text;  // the float's shortest decimal
    EXPECT_NE(text.find("\"one\": 1,"), std::string::npos) << text;
    EXPECT_NE(text.find("\"v\": [0.25, -2, 1e-07]"), std::string::npos) << text;
    EXPECT_EQ(json::quoted("a\"b\\"), "\"a\\\"b\\\\\"");
    // Short containers stay on one line; a long one gets a member a line.
    EXPECT_EQ(json::write(json::Json::array({1, 2})), "[1, 2]");
    const json::Json long_list = json::Json::array({std::string(70, 'a'), std::string(70, 'b')});
    EXPECT_EQ(json::write(long_list), "[\n  \"" + std::string(70, 'a') + "\",\n  \"" + std::string(70, 'b') + "\"\n]");
}

TEST(Utf8, IllFormedSequencesBecomeOneReplacementEach) {
    EXPECT_EQ(validUtf8("plain"), "plain");
    EXPECT_EQ(validUtf8("caf\xe9"), "caf\xef\xbf\xbd");
    EXPECT_EQ(validUtf8("\xe2\x82\xac"), "\xe2\x82\xac");           // the euro sign
    EXPECT_EQ(validUtf8("\xe2\x82"), "\xef\xbf\xbd");               // truncated: one U+FFFD
    EXPECT_EQ(validUtf8("\xc0\xaf"), "\xef\xbf\xbd\xef\xbf\xbd");   // overlong
    EXPECT_EQ(validUtf8("\xed\xa0\x80"), "\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd");  // a surrogate
    EXPECT_EQ(validUtf8("\xf4\x90\x80\x80").substr(0, 3), "\xef\xbf\xbd");       // past U+10FFFF
    EXPECT_TRUE(isValidUtf8("\xf0\x9f\x98\x80"));
    EXPECT_FALSE(isValidUtf8("\xff"));
}

// A report of presets named in Latin-1 and with control characters parses with a strict reader, as
// JSON and as XML (every byte of the XML is UTF-8 and no XML-forbidden character is left).
TEST(BatchReport, NamesOfAnyBytesGiveValidReports) {
    BatchReport r;
    JobResult j;
    j.name = "caf\xe9/\x01z\xef\xbf\xbf.toml";
    j.preset = "presets/" + j.name;
    j.status = JobStatus::Error;
    j.message = "bad \xff byte";
    r.results.push_back(j);
    r.seconds = 3e29;
    const json::Json back = json::parse(reportJson(r));
    EXPECT_EQ(back.at("results")[0].at("name").get<std::string>(), "caf\xef\xbf\xbd/\x01z\xef\xbf\xbf.toml");
    EXPECT_DOUBLE_EQ(back.at("summary").at("seconds").get<double>(), 3e29);
    // Written as valid JSON, but read back it is no duration this program measured: refused, naming it.
    EXPECT_THROW(parseReportJson(reportJson(r)), std::runtime_error);
    r.seconds = 12.5;
    const BatchReport again = parseReportJson(reportJson(r));
    EXPECT_EQ(again.results.at(0).status, JobStatus::Error);
    const std::string xml = reportJunitXml(r);
    EXPECT_TRUE(isValidUtf8(xml));
    EXPECT_EQ(xml.find('\x01'), std::string::npos);
    EXPECT_EQ(xml.find("\xef\xbf\xbf"), std::string::npos);
    EXPECT_NE(xml.find("caf\xef\xbf\xbd"), std::string::npos);
}

TEST(BatchReport, SummaryJsonAndJunitAgree) {
    BatchReport r;
    r.seconds = 7.06;
    JobResult ok;
    ok.name = ok.preset = "a.toml";
    JobResult failed = ok;
    failed.name = "sub/b&c.toml";
    failed.status = JobStatus::Failed;
    failed.message = "max 9/255 <worst>";
    failed.compare = CompareResult{};
    JobResult error = ok;
    error.name = "c.toml";
    error.status = JobStatus::Error;
    error.message = "c.toml:2:9: output.width: must be in [1, 16384], got -1";
    r.results = {ok, ok, failed, error};
    EXPECT_EQ(summaryLine(r), "4 rendered, 2 ok, 1 failed comparison, 1 error in 7.1 s");
    const BatchReport back = parseReportJson(reportJson(r));
    ASSERT_EQ(back.results.size(), 4u);
    EXPECT_EQ(back.results[2].status, JobStatus::Failed);
    EXPECT_EQ(back.results[2].name, "sub/b&c.toml");
    EXPECT_TRUE(back.results[2].compare.has_value());
    EXPECT_EQ(back.results[3].message, error.message);
    const std::string xml = reportJunitXml(r);
    EXPECT_NE(xml.find("tests=\"4\" failures=\"1\" errors=\"1\""), std::string::npos) << xml;
    EXPECT_NE(xml.find("classname=\"presets.sub\" name=\"b&amp;c.toml\""), std::string::npos) << xml;
    EXPECT_NE(xml.find("message=\"max 9/255 &lt;worst&gt;\""), std::string::npos) << xml;
    EXPECT_EQ(batchExitCode(r), 2);
    r.results.pop_back();
    EXPECT_EQ(batchExitCode(r), 3);
}

// The report written entry by entry (ReportWriter, which --merge-reports streams through) is the text of
// the whole report as one JSON value: empty, one short entry (its array on one line), long entries
// (one a line), the thresholds.
TEST(BatchReport, WrittenEntryByEntryItIsTheWholeValuesText) {
    BatchReport r;
    r.seconds = 2.5;
    EXPECT_EQ(reportJson(r), json::write(reportValue(r)) + "\n");
    JobResult a;
    a.name = a.preset = "a.toml";
    r.results.push_back(a);
    EXPECT_EQ(reportJson(r), json::write(reportValue(r)) + "\n");
    EXPECT_NE(reportJson(r).find("\"results\": [{"), std::string::npos) << reportJson(r);
    JobResult b = a;
    b.status = JobStatus::Failed;
    b.compare = CompareResult{};
    b.compare->verdict = CompareVerdict::Fail;
    b.index = 7;
    r.results.push_back(b);
    r.thresholds = CompareThresholds{};
    for (int i = 0; i < 5; ++i) r.results.push_back(a);
    EXPECT_EQ(reportJson(r), json::write(reportValue(r)) + "\n");
    EXPECT_NE(reportJson(r).find("\"results\": [\n    {"), std::string::npos) << reportJson(r);
}

// A strict parse that hands the elements of one array on as they close, each with its text's span.
TEST(Json, AStreamedArrayHandsEachElementWithItsSpan) {
    const std::string text = "{\"a\": {\"results\": [9]},\n \"results\": [{\"x\": [1, {\"y\": 2}]}, 3, \"s\", {}], \"z\": 1}";
    std::vector<std::string> spans;
    std::vector<json::Json> values;
    const json::Json root = json::parseStreamingArray(text, "results", [&](json::Json&& v, size_t b, size_t e) {
        spans.push_back(text.substr(b, e - b));
        values.push_back(std::move(v));
    });
    EXPECT_EQ(spans, (std::vector<std::string>{"{\"x\": [1, {\"y\": 2}]}", "", "", "{}"}));  // containers' spans
    ASSERT_EQ(values.size(), 4u);
    EXPECT_EQ(values[1], 3);
    EXPECT_EQ(values[2], "s");
    EXPECT_EQ(values[0], json::parse(spans[0]));
    EXPECT_EQ(root.at("results"), json::Json::array());
    EXPECT_EQ(root.at("a").at("results"), json::Json::array({9}));  // only the top level's array
    EXPECT_EQ(root.at("z"), 1);
    // Strictness inside the streamed elements: a key twice, with its place.
    try {
        json::parseStreamingArray("{\"results\": [\n{\"k\": 1, \"k\": 2}]}", "results", [](json::Json&&, size_t, size_t) {});
        FAIL();
    } catch (const json::ParseError& e) {
        EXPECT_EQ(e.line, 2u);
    }
}

TEST(Shards, EveryPresetIsInExactlyOneShard) {
    std::vector<PresetJob> jobs;
    for (int i = 0; i < 23; ++i) jobs.push_back({"p" + std::to_string(100 + i) + ".toml", "", ""});
    for (int n : {1, 2, 3, 8, 30}) {
        std::multiset<std::string> seen;
        for (int i = 1; i <= n; ++i)
            for (const PresetJob& j : shardJobs(jobs, Shard{i, n})) seen.insert(j.preset);
        EXPECT_EQ(seen.size(), jobs.size()) << n;
        for (const PresetJob& j : jobs) EXPECT_EQ(seen.count(j.preset), 1u) << n;
    }
    // Counted from 0 (a Slurm array 0..N-1): 0/N is the slice N/N.
    EXPECT_EQ(shardJobs(jobs, Shard{0, 4}).front().preset, shardJobs(jobs, Shard{4, 4}).front().preset);
    EXPECT_TRUE(parseShard("3/8").has_value());
    EXPECT_FALSE(parseShard("9/8").has_value());
    EXPECT_FALSE(parseShard("1/0").has_value());
    EXPECT_FALSE(parseShard("a/2").has_value());
    EXPECT_FALSE(parseShard("2").has_value());
}

TEST(FramePattern, OneIntegerConversionNamesEachFrame) {
    EXPECT_TRUE(isFramePattern("frame_%04d.png"));
    EXPECT_EQ(framePath("frame_%04d.png", 7), "frame_0007.png");
    EXPECT_EQ(framePath("f%d.png", 12345), "f12345.png");
    EXPECT_EQ(framePath("100%%_%3d.png", 5), "100%_  5.png");
    EXPECT_FALSE(isFramePattern("plain.png"));
    EXPECT_FALSE(isFramePattern("%s.png"));
    EXPECT_FALSE(isFramePattern("%d_%d.png"));
    EXPECT_FALSE(isFramePattern("100%%.png"));
}

TEST(OptionSuggestion, ATypoGetsTheNearestOption) {
    const std::vector<std::string> known = {"--preset", "--out", "--out-dir", "--compare", "--compare-dir", "--report"};
    EXPECT_EQ(nearestOption("--preest", known), "--preset");
    EXPECT_EQ(nearestOption("--comapre", known), "--compare");
    EXPECT_EQ(nearestOption("--reprt", known), "--report");
    EXPECT_EQ(nearestOption("--zzzzzzzzzz", known), "");
    EXPECT_EQ(editDistance("kitten", "sitting"), 3);
}

TEST(Animation, TheTracksAtTimeT) {
    Scene s;
    s.camera.position = {0.0f, 1.0f, 4.0f};
    s.animation.duration = 4.0f;
    s.animation.fps = 10.0f;
    s.animation.camera = CameraTrack::Turntable;
    s.animation.turns = 1.0f;
    s.animation.light = LightTrack{0, true, 2.0f};
    s.lights = {Light{}};
    s.lights[0].position = {3.0f, 2.0f, 0.0f};
    s.animation.objects[0].rotate_per_second = {0.0f, 90.0f, 0.0f};
    EXPECT_EQ(animationFrameCount(s.animation), 40);
    EXPECT_DOUBLE_EQ(animationTime(s.animation, 15), 1.5);
    // A quarter of the duration: the camera a quarter turn about +y, the light half a turn.
    const Scene q = animatedScene(s, 1.0);
    EXPECT_NEAR(q.camera.position[0], 4.0f, 1e-5);
    EXPECT_NEAR(q.camera.position[1], 1.0f, 1e-5);
    EXPECT_NEAR(q.camera.position[2], 0.0f, 1e-5);
    EXPECT_NEAR(q.lights[0].position[0], -3.0f, 1e-5);
    EXPECT_NEAR(q.lights[0].position[1], 2.0f, 1e-5);
    EXPECT_NEAR(q.objects[0].transform.rotate[1], 90.0f, 1e-5);
    EXPECT_DOUBLE_EQ(shaderTime(s.animation, 1.5), 1.5);
    s.animation.time = false;
    EXPECT_DOUBLE_EQ(shaderTime(s.animation, 1.5), 0.0);
    // No duration: no animation.
    s.animation.duration = 0.0f;
    EXPECT_EQ(animatedScene(s, 1.0).camera.position, s.camera.position);
    EXPECT_EQ(animationFrameCount(s.animation), 0);
}

}  // namespace
}  // namespace sp
