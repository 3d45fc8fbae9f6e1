#include "headless/grader.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <set>
#include <thread>

#include <toml++/toml.h>

#include "batch/batch_report.h"
#include "batch/json.h"
#include "core/atomic_file.h"
#include "core/bounded_read.h"
#include "core/subprocess.h"
#include "scene/preset.h"

namespace sp {

namespace fs = std::filesystem;

namespace {

struct GradeError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct RubricTest {
    std::string name;
    std::string preset;
    double weight = 100.0;
    CompareThresholds thresholds;
};

constexpr size_t kMaxRubricBytes = size_t(1) << 20;
constexpr size_t kMaxTests = 256;
constexpr size_t kMaxStudents = 10000;
constexpr size_t kMaxMessageBytes = 4000;
constexpr size_t kMaxShaderFileBytes = size_t(16) << 20;  // a student's file replacing one of shaders/

// The reference: a rubric when it holds [[tests]], else one preset worth 100.
std::vector<RubricTest> readRubric(const GradeOptions& opt) {
    std::string text;
    try {
        text = readRegularFile(opt.reference, kMaxRubricBytes * 16);
    } catch (const FileRefused& e) {
        throw GradeError("--reference " + std::string(e.what()));
    }
    toml::table root;
    try {
        root = toml::parse(text, opt.reference);
    } catch (const toml::parse_error& e) {
        throw GradeError(opt.reference + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
    }
    const toml::node* tests = root.get("tests");
    if (!tests) return {RubricTest{fs::path(opt.reference).stem().string(), opt.reference, 100.0, opt.thresholds}};
    auto fail = [&](const toml::node* n, const std::string& key, const std::string& why) -> GradeError {
        return GradeError(opt.reference + ":" + std::to_string(n ? n->source().begin.line : 0) + ": " + key + ": " + why);
    };
    for (auto&& [k, v] : root)
        if (k.str() != "tests") throw fail(&v, std::string(k.str()), "unknown key (a rubric holds [[tests]])");
    const toml::array* arr = tests->as_array();
    if (!arr || arr->empty()) throw fail(tests, "tests", "expected [[tests]] tables, each with a preset");
    if (arr->size() > kMaxTests) throw fail(tests, "tests", "at most 256 tests");
    const fs::path base = fs::path(opt.reference).parent_path();
    std::vector<RubricTest> out;
    std::set<std::string> names;
    for (size_t i = 0; i < arr->size(); ++i) {
        const std::string key = "tests." + std::to_string(i);
        const toml::table* t = arr->get(i)->as_table();
        if (!t) throw fail(arr->get(i), key, "expected a table");
        RubricTest test;
        test.thresholds = opt.thresholds;
        for (auto&& [k, v] : *t) {
            const std::string name(k.str());
            if (name == "preset" && v.as_string()) {
                test.preset = (base / v.as_string()->get()).string();
            } else if (name == "name" && v.as_string()) {
                test.name = v.as_string()->get();
            } else if ((name == "weight" || name == "fail" || name == "fail_percent") && v.is_number()) {
                const double x = v.as_floating_point() ? v.as_floating_point()->get() : double(v.as_integer()->get());
                const double hi = name == "weight" ? 1e6 : name == "fail" ? 255.0 : 100.0;
                if (!std::isfinite(x) || x < 0.0 || x > hi || (name == "weight" && x == 0.0))
                    throw fail(&v, key + "." + name, "must be in " + std::string(name == "weight" ? "(0, " : "[0, ") +
                                                         std::to_string(int(hi)) + "]");
                if (name == "weight") test.weight = x;
                else if (name == "fail") test.thresholds.fail = x;
                else test.thresholds.fail_percent = x;
            } else {
                throw fail(&v, key + "." + name,
                           name == "preset" || name == "name" ? "expected a string"
                           : name == "weight" || name == "fail" || name == "fail_percent"
                               ? "expected a number"
                               : "unknown key (preset, name, weight, fail, fail_percent)");
            }
        }
        if (test.preset.empty()) throw fail(t, key, "needs preset = \"FILE.toml\"");
        if (test.name.empty()) test.name = fs::path(test.preset).stem().string();
        if (!names.insert(test.name).second) throw fail(t, key + ".name", "\"" + test.name + "\" names two tests");
        out.push_back(test);
    }
    return out;
}

// The submissions: each subfolder of `dir`; a folder without subfolders is one submission itself.
std::vector<fs::path> submissions(const std::string& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw GradeError("--grade " + dir + ": not a directory");
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        if (e.is_directory(ec) && e.path().filename().string()[0] != '.') out.push_back(e.path());
        if (out.size() > kMaxStudents) throw GradeError("--grade " + dir + ": more than 10,000 submissions");
    }
    if (out.empty()) out.push_back(fs::path(dir));
    std::sort(out.begin(), out.end());
    return out;
}

// A child render: its exit, what it said, and whether it was killed for time or crashed.
struct ChildRun {
    int exit_code = -1;
    int signal = 0;
    bool timed_out = false;
    std::string err;
};

ChildRun runChild(const std::vector<std::string>& args, double timeout_s, const std::string& log) {
    std::string why;
    std::optional<Subprocess> child = Subprocess::spawn(
        {"/proc/self/exe", args, {ChildFd::read("/dev/null", 0), ChildFd::write("/dev/null", 1), ChildFd::write(log, 2)}, false},
        &why);
    if (!child) throw std::runtime_error("cannot start a render: " + why);
    ChildRun r;
    // The child's own watchdog ends a looping shader at --timeout; this one is for a driver that hangs.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                                 std::chrono::duration<double>(timeout_s + 15.0));
    std::optional<ExitStatus> status = child->waitUntil(deadline);
    if (!status) {
        child->kill(SIGKILL);
        status = child->wait();
        r.timed_out = true;
    }
    r.exit_code = status->code;
    r.signal = status->signal;
    try {
        r.err = readRegularFile(log, size_t(1) << 20);
    } catch (const std::exception&) {
    }
    if (r.err.find("timed out after") != std::string::npos) r.timed_out = true;
    return r;
}

std::string firstLines(const std::string& text) {
    std::string t = text.substr(0, kMaxMessageBytes);
    while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
    return t;
}

// The shader files of the playground (shaders/*.vert, .frag, .geom, .glsl) by file name.
std::set<std::string> builtinShaderNames(const std::string& shader_dir) {
    std::set<std::string> names;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(shader_dir, ec))
        if (e.is_regular_file(ec)) names.insert(e.path().filename().string());
    return names;
}

// What a student's folder puts in place of the preset's shaders: --set for the custom ones, and
// a shader folder with the student's built-in replacements over the playground's own.
struct Substitution {
    std::vector<std::string> sets;
    std::string shader_dir;          // "" when the student replaces no built-in shader
    std::vector<std::string> used;   // the student's files used, relative to their folder
    std::vector<std::string> wanted; // the files looked for, for the message when none is there
    std::vector<std::string> kept;   // of those, the ones the folder lacks: the reference's are drawn
    std::string refused;             // a student file too large to take: the test scores 0 with this
};

Substitution substitute(const Scene& scene, const fs::path& student, const std::string& shader_dir,
                        const fs::path& work) {
    Substitution s;
    std::error_code ec;
    for (const auto& [key, rel] : {std::pair<std::string, std::string>{"shading.vertex", scene.shading.vertex},
                                   {"shading.fragment", scene.shading.fragment}}) {
        if (rel.empty()) continue;
        s.wanted.push_back(rel);
        bool found = false;
        for (const fs::path& candidate : {student / rel, student / fs::path(rel).filename()}) {
            if (fs::is_regular_file(candidate, ec)) {
                s.sets.push_back(key + "=\"" + fs::absolute(candidate).lexically_normal().string() + "\"");
                s.used.push_back(candidate.lexically_relative(student).string());
                found = true;
                break;
            }
        }
        if (!found) s.kept.push_back(rel);
    }
    const std::set<std::string> builtins = builtinShaderNames(shader_dir);
    std::vector<fs::path> replaced;
    for (const auto& e : fs::directory_iterator(student, ec))
        if (e.is_regular_file(ec) && builtins.count(e.path().filename().string())) replaced.push_back(e.path());
    if (!replaced.empty()) {
        // The playground's shaders, the student's files over them. Copies, not links: an #include is
        // resolved to the real file and must stay inside the shader folder.
        const fs::path overlay = work / "shaders";
        fs::remove_all(overlay, ec);
        fs::create_directories(overlay, ec);
        for (const std::string& name : builtins)
            fs::copy_file(fs::path(shader_dir) / name, overlay / name, fs::copy_options::overwrite_existing, ec);
        for (const fs::path& p : replaced) {
            try {
                checkRegularFile(p.string(), kMaxShaderFileBytes);
            } catch (const FileRefused& e) {
                s.refused = e.what();
                break;
            }
            fs::copy_file(p, overlay / p.filename(), fs::copy_options::overwrite_existing, ec);
            s.used.push_back(p.filename().string());
        }
        s.shader_dir = overlay.string();
    }
    return s;
}

// Scores and seconds as the reports write numbers: the shortest decimal that reads back the same.
std::string number(double v) { return json::write(json::number(v)); }

struct TestGrade {
    std::string name;
    double score = 0.0, max_score = 0.0;
    std::string output;
    JobResult job;
};

// Gradescope's results.json: https://gradescope-autograders.readthedocs.io (Autograder Specifications).
std::string gradescopeJson(const std::vector<TestGrade>& tests, double score) {
    json::Json list = json::Json::array();
    for (const TestGrade& t : tests)
        list.push_back({{"name", t.name}, {"score", json::number(t.score)}, {"max_score", json::number(t.max_score)},
                        {"output", t.output}});
    return json::write({{"score", json::number(score)}, {"tests", std::move(list)}}) + "\n";
}

std::string safeName(const std::string& s) {
    std::string out;
    for (char c : s) out += (std::isalnum((unsigned char)c) || c == '-' || c == '_' || c == '.') ? c : '_';
    return out.empty() ? "_" : out;
}

}  // namespace

namespace {

// A name for the CSV: quoted, with "" for ", when it holds a comma, a quote or a newline.
std::string csvField(const std::string& who) {
    if (who.find_first_of(",\"\n") == std::string::npos) return who;
    std::string q = "\"";
    for (char c : who) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

// The grading of a class: the references rendered once, then each student's files in their place,
// rendered in a child process with a time limit and compared with the reference.
class Grader {
public:
    Grader(const GradeOptions& opt, const ResourceDirs& dirs) : opt_(opt), dirs_(dirs), out_(opt.out_dir) {}

    int run() {
        const auto start = std::chrono::steady_clock::now();
        if (int code = readInputs(); code != 0) return code;
        if (int code = renderReferences(); code != 0) return code;
        report_.thresholds = opt_.thresholds;
        for (const RubricTest& t : tests_) total_max_ += t.weight;
        for (const fs::path& student : students_)
            if (int code = gradeStudent(student); code != 0) return code;
        report_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        try {
            writeFileAtomically((out_ / "grades.csv").string(), csv_);
            if (!opt_.report.empty()) writeFileAtomically(opt_.report, reportFor(opt_.report, report_));
        } catch (const std::exception& e) {
            std::cerr << "playground: " << e.what() << "\n";
            return 2;
        }
        std::cout << students_.size() << " graded, mean "
                  << number(std::round(100.0 * class_sum_ / double(students_.size())) / 100.0) << " / "
                  << number(total_max_) << "; " << summaryLine(report_) << std::endl;
        return 0;
    }

private:
    // The rubric, the submissions and the output folder; 2 (bad input) with the message when one is wrong.
    int readInputs() {
        try {
            tests_ = readRubric(opt_);
            students_ = submissions(opt_.students);
            if (!opt_.report.empty() && !isReportPath(opt_.report))
                throw GradeError("--report " + opt_.report + ": the name must end in .json or .xml");
            if (!opt_.gradescope.empty() && students_.size() != 1)
                throw GradeError("--gradescope writes one submission's results.json; " + opt_.students + " holds " +
                                 std::to_string(students_.size()) + " (each gets OUT/<student>/results.json)");
        } catch (const std::exception& e) {
            std::cerr << "playground: " << e.what() << "\n";
            return 2;
        }
        std::error_code ec;
        fs::create_directories(out_ / "_reference", ec);
        if (ec) {
            std::cerr << "playground: --out-dir " << opt_.out_dir << ": " << ec.message() << "\n";
            return 2;
        }
        return 0;
    }

    // The child's command line common to the references and the students.
    std::vector<std::string> childArgs(const std::string& preset) const {
        std::vector<std::string> a = {"shader-playground", "--headless", "--preset", preset, "--timeout",
                                      number(opt_.timeout_seconds)};
        for (const std::string& s : opt_.overrides) a.insert(a.end(), {"--set", s});
        if (opt_.width > 0) a.insert(a.end(), {"--width", std::to_string(opt_.width)});
        if (opt_.height > 0) a.insert(a.end(), {"--height", std::to_string(opt_.height)});
        return a;
    }

    // The reference renders first: a reference that does not render is the teacher's to fix.
    int renderReferences() {
        for (const RubricTest& t : tests_) {
            const std::string png = (out_ / "_reference" / (safeName(t.name) + ".png")).string();
            std::vector<std::string> args = childArgs(t.preset);
            args.insert(args.end(), {"--out", png});
            const ChildRun r = runChild(args, opt_.timeout_seconds, (out_ / "_reference" / ".log").string());
            if (r.exit_code != 0) {
                std::cerr << "playground: the reference " << t.preset << " does not render:\n" << firstLines(r.err) << "\n";
                return r.exit_code == 1 ? 1 : 2;
            }
            try {
                std::vector<Override> ov;
                for (const std::string& s : opt_.overrides) ov.push_back(parseOverride(s));
                scenes_.push_back(loadPresetFile(t.preset, ov));
            } catch (const std::exception& e) {
                std::cerr << e.what() << "\n";
                return 2;
            }
            references_.push_back(png);
        }
        return 0;
    }

    // The score of a render that ran: from the child's report of its comparison with the reference.
    void scoreRender(const RubricTest& t, size_t i, const Substitution& sub, const std::string& child_report,
                     const std::string& png, const std::string& diff, TestGrade& g) const {
        try {
            const BatchReport child = parseReportJson(readRegularFile(child_report, size_t(16) << 20));
            if (child.results.empty() || !child.results.front().compare)
                throw std::runtime_error("the render's report has no comparison");
            const CompareResult& c = *child.results.front().compare;
            if (c.verdict == CompareVerdict::SizeMismatch) throw std::runtime_error(child.results.front().message);
            const double share = shareWithin(c);
            g.score = std::round(t.weight * share * 100.0) / 100.0;
            const std::string kept = joined(sub.kept);
            g.output = "files: " + joined(sub.used) + (kept.empty() ? "" : " (not in the folder, the reference's: " + kept + ")") +
                       "\n" + number(100.0 * share) + "% of the pixels within " + number(t.thresholds.fail) +
                       "/255 of the reference (" + child.results.front().message + ")\ndiff: " + diff;
            g.job.compare = c;
            g.job.output = png;
            g.job.diff = diff;
            g.job.reference = references_[i];
            g.job.status = c.failingPercent() > t.thresholds.fail_percent ? JobStatus::Failed : JobStatus::Ok;
        } catch (const std::exception& e) {
            g.output = std::string("the comparison failed: ") + e.what();
            g.job.status = JobStatus::Error;
        }
    }

    // The student's files rendered in place of the reference's and compared with it.
    void renderSubmission(const RubricTest& t, size_t i, const Substitution& sub, const fs::path& dir, TestGrade& g) const {
        const std::string png = (dir / (safeName(t.name) + ".png")).string();
        const std::string diff = (dir / (safeName(t.name) + ".diff.png")).string();
        const std::string child_report = (dir / ("." + safeName(t.name) + ".json")).string();
        std::vector<std::string> args = childArgs(t.preset);
        for (const std::string& s : sub.sets) args.insert(args.end(), {"--set", s});
        if (!sub.shader_dir.empty()) args.insert(args.end(), {"--shader-dir", sub.shader_dir});
        // The child compares with every pixel allowed to fail: the grade wants the figures, not exit 3.
        args.insert(args.end(), {"--out", png, "--compare", references_[i], "--diff", diff, "--fail",
                                 number(t.thresholds.fail), "--fail-percent", "100", "--report", child_report});
        const ChildRun r = runChild(args, opt_.timeout_seconds, (dir / ".log").string());
        if (r.timed_out) {
            g.output = "the render did not finish in " + number(opt_.timeout_seconds) + " s (a shader that loops forever?)";
            g.job.status = JobStatus::Error;
        } else if (r.signal) {
            g.output = "the render crashed (signal " + std::to_string(r.signal) + ", " + strsignal(r.signal) +
                       "): the driver may have failed on the shader";
            g.job.status = JobStatus::Error;
        } else if (r.exit_code != 0 && r.exit_code != 3) {
            g.output = (r.exit_code == 2 ? "the shaders do not compile or the render failed:\n" : "the render failed:\n") +
                       firstLines(r.err);
            g.job.status = JobStatus::Error;
        } else {
            scoreRender(t, i, sub, child_report, png, diff, g);
        }
        std::error_code ec;
        fs::remove(child_report, ec);
    }

    // One rubric test of one student.
    TestGrade gradeTest(size_t i, const fs::path& student, const std::string& who, const fs::path& dir) const {
        const RubricTest& t = tests_[i];
        const auto t0 = std::chrono::steady_clock::now();
        TestGrade g;
        g.name = t.name;
        g.max_score = t.weight;
        g.job.name = who + "/" + t.name;
        g.job.preset = student.string();
        g.job.max_score = t.weight;
        const Substitution sub = substitute(scenes_[i], student, dirs_.shaders, dir / ("." + safeName(t.name)));
        if (!sub.refused.empty()) {
            g.output = "not graded: " + sub.refused;
            g.job.status = JobStatus::Error;
        } else if (sub.used.empty()) {
            const std::string wanted = joined(sub.wanted);
            g.output = "no shader to grade: the folder has " +
                       (wanted.empty() ? std::string("no file named as one of the playground's shaders")
                                       : "none of " + wanted + ", nor a file named as one of the playground's shaders");
            g.job.status = JobStatus::Error;
        } else {
            renderSubmission(t, i, sub, dir, g);
        }
        std::error_code ec;
        fs::remove_all(dir / ("." + safeName(t.name)), ec);
        g.job.score = g.score;
        g.job.message = g.output;
        g.job.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return g;
    }

    // Every test of one student: its results.json, its line on stdout and in the CSV.
    int gradeStudent(const fs::path& student) {
        const std::string who = student.filename().string().empty() ? student.string() : student.filename().string();
        const fs::path dir = out_ / safeName(who);
        std::error_code ec;
        fs::create_directories(dir, ec);
        std::vector<TestGrade> grades;
        double score = 0.0;
        for (size_t i = 0; i < tests_.size(); ++i) {
            grades.push_back(gradeTest(i, student, who, dir));
            score += grades.back().score;
            report_.results.push_back(grades.back().job);
        }
        fs::remove(dir / ".log", ec);
        score = std::round(score * 100.0) / 100.0;
        class_sum_ += score;
        const std::string results = gradescopeJson(grades, score);
        try {
            writeFileAtomically((dir / "results.json").string(), results);
            if (!opt_.gradescope.empty()) writeFileAtomically(opt_.gradescope, results);
        } catch (const std::exception& e) {
            std::cerr << "playground: " << e.what() << "\n";
            return 2;
        }
        std::string line = who + ": " + number(score) + " / " + number(total_max_);
        for (const TestGrade& g : grades)
            if (g.job.status == JobStatus::Error) line += "\n  " + g.name + ": 0: " + g.output.substr(0, g.output.find('\n'));
        std::cout << line << std::endl;
        csv_ += csvField(who) + "," + number(score) + "," + number(total_max_) + "\n";
        return 0;
    }

    const GradeOptions& opt_;
    const ResourceDirs& dirs_;
    const fs::path out_;
    std::vector<RubricTest> tests_;
    std::vector<fs::path> students_;
    std::vector<std::string> references_;  // one PNG per test
    std::vector<Scene> scenes_;            // the tests' presets, loaded
    BatchReport report_;
    std::string csv_ = "student,score,max_score\n";
    double total_max_ = 0.0, class_sum_ = 0.0;
};

}  // namespace

int runGrader(const GradeOptions& opt, const ResourceDirs& dirs) { return Grader(opt, dirs).run(); }
}  // namespace sp
