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

#include "batch/batch_report.h"
#include "batch/json.h"
#include "core/atomic_file.h"
#include "core/bounded_read.h"
#include "core/file_names.h"
#include "core/private_folder.h"
#include "core/program_name.h"
#include "core/subprocess.h"
#include "core/utf8.h"
#include "headless/grade_rubric.h"
#include "headless/grade_submission.h"
#include "headless/output_files.h"
#include "scene/preset.h"

namespace sp {

namespace fs = std::filesystem;

namespace {

constexpr size_t kMaxMessageBytes = 4000;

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

// Scores and seconds as the reports write numbers: the shortest decimal that reads back the same.
std::string number(double v) { return json::write(json::number(v)); }

struct TestGrade {
    std::string name;
    double score = 0.0, max_score = 0.0;
    std::string output;
    JobResult job;
};

// Gradescope's results.json: https://gradescope-autograders.readthedocs.io (Autograder Specifications).
// extra_data: the student's folder name as it was (invalid UTF-8 as U+FFFD) and the output folder's.
std::string gradescopeJson(const std::vector<TestGrade>& tests, double score, const std::string& who,
                           const std::string& folder) {
    json::Json list = json::Json::array();
    for (const TestGrade& t : tests)
        list.push_back({{"name", t.name}, {"score", json::number(t.score)}, {"max_score", json::number(t.max_score)},
                        {"output", t.output}});
    return json::write({{"score", json::number(score)},
                        {"tests", std::move(list)},
                        {"extra_data", {{"student", validUtf8(who)}, {"folder", folder}}}}) +
           "\n";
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

// The grading of a class: the references rendered once (each also without its objects, the background
// the score's covered pixels are told from), then each student's files in their place, rendered in a
// child process with a time limit and compared with the reference.
//
// Layout of OUT (no student can reach the grader's own files or another student's: folder and file
// names come from core/file_names, one-to-one, never with a '.' or a leading '_'):
//   OUT/grades.csv                    student,score,max_score,folder
//   OUT/_reference/TEST.png           the reference render, TEST.background.png without its objects
//   OUT/STUDENT/results.json          Gradescope's format; extra_data names the student as given
//   OUT/STUDENT/TEST.png, TEST.diff.png
// Each submission is copied into a private folder first (headless/grade_submission.h) and rendered from
// there with --no-preset-includes: a student's file reaches neither the teacher's folder nor a link.
class Grader {
public:
    Grader(const GradeOptions& opt, const ResourceDirs& dirs) : opt_(opt), dirs_(dirs), out_(opt.out_dir) {}

    int run() {
        const auto start = std::chrono::steady_clock::now();
        if (int code = readInputs(); code != 0) return code;
        if (int code = renderReferences(); code != 0) return code;
        report_.thresholds = opt_.thresholds;
        for (const RubricTest& t : tests_) total_max_ += t.weight;
        for (size_t k = 0; k < students_.size(); ++k)
            if (int code = gradeStudent(students_[k], k); code != 0) return code;
        report_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        try {
            writeFileAtomically((out_ / "grades.csv").string(), csv_);
            if (!opt_.report.empty()) writeFileAtomically(opt_.report, reportFor(opt_.report, report_));
        } catch (const std::exception& e) {
            std::cerr << programPrefix() << e.what() << "\n";
            return 2;
        }
        std::cout << students_.size() << " graded, mean "
                  << number(std::round(100.0 * class_sum_ / double(students_.size())) / 100.0) << " / "
                  << number(total_max_) << "; " << summaryLine(report_) << std::endl;
        return 0;
    }

private:
    // The rubric, the submissions, the output folder and the private one; 2 (bad input) with the message
    // when one is wrong, 1 when no private folder can be made.
    int readInputs() {
        try {
            tests_ = readRubric(opt_.reference, opt_.thresholds);
            students_ = listSubmissions(opt_.students);
            if (!opt_.report.empty() && !isReportPath(opt_.report))
                throw GradeError("--report " + opt_.report + ": the name must end in .json or .xml");
            if (!opt_.gradescope.empty() && students_.size() != 1)
                throw GradeError("--gradescope writes one submission's results.json; " + opt_.students + " holds " +
                                 std::to_string(students_.size()) + " (each gets OUT/<student>/results.json)");
        } catch (const std::exception& e) {
            std::cerr << programPrefix() << e.what() << "\n";
            return 2;
        }
        std::error_code ec;
        fs::create_directories(out_ / "_reference", ec);
        if (ec) {
            std::cerr << programPrefix() << "--out-dir " << opt_.out_dir << ": " << ec.message() << "\n";
            return 2;
        }
        try {
            work_ = std::make_unique<PrivateFolder>("grade");
        } catch (const std::exception& e) {
            std::cerr << programPrefix() << e.what() << "\n";
            return 1;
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

    std::string log(const std::string& name) const { return (fs::path(work_->path()) / name).string(); }

    // One render of the reference preset (the reference itself, or its background); 0 or the exit code.
    int renderReference(const RubricTest& t, const std::vector<std::string>& extra, const std::string& png) const {
        std::vector<std::string> args = childArgs(t.preset);
        args.insert(args.end(), extra.begin(), extra.end());
        args.insert(args.end(), {"--out", png});
        const ChildRun r = runChild(args, opt_.timeout_seconds, log("reference.log"));
        if (r.exit_code == 0) return 0;
        std::cerr << programPrefix() << "the reference " << t.preset << " does not render:\n" << firstLines(r.err) << "\n";
        return r.exit_code == 1 ? 1 : 2;
    }

    // The reference renders first: a reference that does not render is the teacher's to fix.
    int renderReferences() {
        for (const RubricTest& t : tests_) {
            try {
                std::vector<Override> ov;
                for (const std::string& s : opt_.overrides) ov.push_back(parseOverride(s));
                scenes_.push_back(loadPresetFile(t.preset, ov));
            } catch (const std::exception& e) {
                std::cerr << e.what() << "\n";
                return 2;
            }
            const fs::path base = out_ / "_reference" / portableFileName(t.name);
            const std::string png = base.string() + ".png", background = base.string() + ".background.png";
            if (int code = renderReference(t, {}, png); code != 0) return code;
            // The same frame without its objects: what is not covered.
            if (int code = renderReference(t, {"--background-only"}, background); code != 0) return code;
            references_.push_back(png);
            backgrounds_.push_back(background);
        }
        return 0;
    }

    // The score of a render that ran: its covered pixels against the reference's (image_compare.h), the
    // comparison's figures from the child's report.
    void scoreRender(const RubricTest& t, size_t i, const Substitution& sub, const std::string& child_report,
                     const std::string& png, const std::string& diff, TestGrade& g) const {
        try {
            const BatchReport child = parseReportJson(readRegularFile(child_report, size_t(16) << 20));
            if (child.results.empty() || !child.results.front().compare)
                throw std::runtime_error("the render's report has no comparison");
            const CompareResult& c = *child.results.front().compare;
            if (c.verdict == CompareVerdict::SizeMismatch) throw std::runtime_error(child.results.front().message);
            const CoveredShare covered = coveredShare(readReferencePng(png), readReferencePng(references_[i]),
                                                      readReferencePng(backgrounds_[i]), t.thresholds.fail);
            const double share = covered.share();
            g.score = std::round(t.weight * share * 100.0) / 100.0;
            const std::string kept = joined(sub.kept);
            g.output = "files: " + joined(sub.used) + (kept.empty() ? "" : " (not in the folder, the reference's: " + kept + ")") +
                       "\n" + number(100.0 * share) + "% of the " + std::to_string(covered.counted) +
                       " pixels the reference or the render covers are within " + number(t.thresholds.fail) +
                       "/255 of the reference (the whole frame: " + child.results.front().message + ")\ndiff: " + diff;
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

    // What a render that did not finish or failed scores (0) and says; false when it ran.
    static bool renderFailed(const ChildRun& r, double timeout, TestGrade& g) {
        if (r.timed_out) {
            g.output = "the render did not finish in " + number(timeout) + " s (a shader that loops forever?)";
        } else if (r.signal) {
            g.output = "the render crashed (signal " + std::to_string(r.signal) + ", " + strsignal(r.signal) +
                       "): the driver may have failed on the shader";
        } else if (r.exit_code != 0 && r.exit_code != 3) {
            g.output = (r.exit_code == 2 ? "the shaders do not compile or the render failed:\n" : "the render failed:\n") +
                       firstLines(r.err);
        } else {
            return false;
        }
        g.job.status = JobStatus::Error;
        return true;
    }

    // The student's files rendered in place of the reference's and compared with it.
    void renderSubmission(const RubricTest& t, size_t i, const Substitution& sub, const fs::path& dir,
                          const fs::path& work, TestGrade& g) const {
        const std::string name = portableFileName(t.name);
        const std::string png = (dir / (name + ".png")).string();
        const std::string diff = (dir / (name + ".diff.png")).string();
        const std::string child_report = (work / "report.json").string();
        std::vector<std::string> args = childArgs(t.preset);
        for (const std::string& s : sub.sets) args.insert(args.end(), {"--set", s});
        if (!sub.shader_dir.empty()) args.insert(args.end(), {"--shader-dir", sub.shader_dir});
        // The child compares with every pixel allowed to fail: the grade wants the figures, not exit 3.
        args.insert(args.end(), {"--no-preset-includes", "--out", png, "--compare", references_[i], "--diff", diff,
                                 "--fail", number(t.thresholds.fail), "--fail-percent", "100", "--report", child_report});
        const ChildRun r = runChild(args, opt_.timeout_seconds, (work / "render.log").string());
        if (!renderFailed(r, opt_.timeout_seconds, g)) scoreRender(t, i, sub, child_report, png, diff, g);
    }

    // Why a test of a submission was not rendered (0): no file to grade, or one it holds that was left out
    // of the copy (a link, a FIFO, too big): that one is not replaced by the reference's.
    static std::string nothingToGrade(const Substitution& sub) {
        if (!sub.why_missing.empty()) return "not graded: " + joined(sub.why_missing);
        const std::string wanted = joined(sub.wanted);
        return "no shader to grade: the folder has " +
               (wanted.empty() ? std::string("no file named as one of the playground's shaders")
                               : "none of " + wanted + ", nor a file named as one of the playground's shaders");
    }

    // One rubric test of one student.
    TestGrade gradeTest(size_t i, const SandboxedSubmission& submission, const std::string& who, const fs::path& dir,
                        const fs::path& work) const {
        const RubricTest& t = tests_[i];
        const auto t0 = std::chrono::steady_clock::now();
        TestGrade g;
        g.name = t.name;
        g.max_score = t.weight;
        g.job.name = who + "/" + t.name;
        g.job.preset = submission.root.string();
        g.job.max_score = t.weight;
        const fs::path test_work = work / ("test-" + std::to_string(i));
        std::error_code ec;
        fs::create_directories(test_work, ec);
        const Substitution sub = substitute(scenes_[i], submission, dirs_.shaders, test_work);
        if (sub.used.empty() || !sub.why_missing.empty()) {
            g.output = nothingToGrade(sub);
            g.job.status = JobStatus::Error;
        } else {
            renderSubmission(t, i, sub, dir, test_work, g);
        }
        fs::remove_all(test_work, ec);
        g.job.score = g.score;
        g.job.message = g.output;
        g.job.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return g;
    }

    // Every test of one student: its results.json, its line on stdout and in the CSV.
    int gradeStudent(const fs::path& student, size_t index) {
        const std::string who = student.filename().string().empty() ? student.string() : student.filename().string();
        const std::string folder = portableFileName(who);
        const fs::path dir = out_ / folder, work = fs::path(work_->path()) / ("student-" + std::to_string(index));
        std::error_code ec;
        fs::create_directories(dir, ec);
        fs::create_directories(work, ec);
        std::vector<TestGrade> grades;
        double score = 0.0;
        try {
            const SandboxedSubmission submission = sandboxSubmission(student, work / "submission");
            for (size_t i = 0; i < tests_.size(); ++i) {
                grades.push_back(gradeTest(i, submission, who, dir, work));
                if (!submission.copy.stopped.empty())
                    grades.back().output += "\n(the copy of the folder stopped at " + submission.copy.stopped + ")";
                score += grades.back().score;
                report_.results.push_back(grades.back().job);
            }
        } catch (const std::exception& e) {
            std::cerr << programPrefix() << e.what() << "\n";
            return 1;
        }
        fs::remove_all(work, ec);
        score = std::round(score * 100.0) / 100.0;
        class_sum_ += score;
        return writeStudent(who, folder, dir, grades, score);
    }

    int writeStudent(const std::string& who, const std::string& folder, const fs::path& dir,
                     const std::vector<TestGrade>& grades, double score) {
        const std::string results = gradescopeJson(grades, score, who, folder);
        try {
            writeFileAtomically((dir / "results.json").string(), results);
            if (!opt_.gradescope.empty()) writeFileAtomically(opt_.gradescope, results);
        } catch (const std::exception& e) {
            std::cerr << programPrefix() << e.what() << "\n";
            return 2;
        }
        std::string line = who + ": " + number(score) + " / " + number(total_max_);
        for (const TestGrade& g : grades)
            if (g.job.status == JobStatus::Error) line += "\n  " + g.name + ": 0: " + g.output.substr(0, g.output.find('\n'));
        std::cout << line << std::endl;
        csv_ += csvField(validUtf8(who)) + "," + number(score) + "," + number(total_max_) + "," + folder + "\n";
        return 0;
    }

    const GradeOptions& opt_;
    const ResourceDirs& dirs_;
    const fs::path out_;
    std::unique_ptr<PrivateFolder> work_;  // the sandboxes, logs and child reports
    std::vector<RubricTest> tests_;
    std::vector<fs::path> students_;
    std::vector<std::string> references_, backgrounds_;  // one PNG each per test
    std::vector<Scene> scenes_;                          // the tests' presets, loaded
    BatchReport report_;
    std::string csv_ = "student,score,max_score,folder\n";
    double total_max_ = 0.0, class_sum_ = 0.0;
};

}  // namespace

int runGrader(const GradeOptions& opt, const ResourceDirs& dirs) { return Grader(opt, dirs).run(); }
}  // namespace sp
