// What a batch of headless renders found, one entry per preset, and the
// forms CI systems and graders read it in: JSON (--report x.json), JUnit XML
// (--report x.xml: GitLab, Jenkins and GitHub's test reporters), and the
// closing summary line. --merge-reports reads the JSON form back.
#pragma once

#include <functional>
#include <optional>
#include <string_view>
#include <string>
#include <vector>

#include "batch/image_compare.h"
#include "batch/json.h"

namespace sp {

enum class JobStatus { Ok, Failed, Error };
const char* toString(JobStatus s);  // "ok", "failed", "error"

struct JobResult {
    std::string name;    // the preset's path relative to its batch root ("sub/x.toml"): the test's name
    std::string preset;  // the path as given
    JobStatus status = JobStatus::Ok;
    std::string message;  // the error (with file:line) or the comparison's line
    std::string output;   // the PNG written; "" when none
    double seconds = 0.0;
    // A comparison, when one was asked for.
    std::string reference;
    std::optional<CompareResult> compare;
    bool warning = false;            // passed, with pixels over the warn threshold
    std::string diff;                // the difference image written; "" when none
    bool reference_updated = false;  // --update-references wrote the render as the reference
    // Grading: the score out of max_score; negative when not graded.
    double score = -1.0, max_score = 0.0;
    long long index = -1;  // the preset's place in the whole (unsharded) batch; -1 when not a batch's
};

struct BatchReport {
    std::vector<JobResult> results;
    double seconds = 0.0;  // wall time of the whole batch
    std::optional<CompareThresholds> thresholds;

    int count(JobStatus s) const;
};

// What a report's head says of the whole batch: counts by status and the wall time.
struct ReportSummary {
    size_t rendered = 0;
    int ok = 0, failed = 0, errors = 0;
    double seconds = 0.0;
    void add(const JobResult& j);  // counts one more entry
};
ReportSummary summarize(const BatchReport& r);

// "48 rendered, 46 ok, 1 failed comparison, 1 error in 7.1 s".
std::string summaryLine(const BatchReport& r);
std::string summaryLine(const ReportSummary& s);

// A report written entry by entry into `sink`, the same text reportJson and reportJunitXml give for
// the whole report, without ever holding it: --merge-reports of millions of entries streams through.
class ReportWriter {
public:
    using Sink = std::function<void(std::string_view)>;
    ReportWriter(bool junit, const ReportSummary& summary, const std::optional<CompareThresholds>& thresholds, Sink sink);
    void add(const JobResult& j);
    void finish();

private:
    bool junit_;
    Sink sink_;
    bool inline_ = true;                      // JSON: the results so far fit on one line
    json::Json pending_ = json::Json::array();  // and are held until they do not
};
std::string reportJson(const BatchReport& r);
std::string reportJunitXml(const BatchReport& r);
// The report for `path`: JUnit XML for a name ending in .xml, else JSON.
std::string reportFor(const std::string& path, const BatchReport& r);
// Whether `path` names a report format: .json or .xml.
bool isReportPath(const std::string& path);
bool isJunitReportPath(const std::string& path);  // ends in .xml

// The report as a JSON value, and its text (reportJson).
json::Json reportValue(const BatchReport& r);
// A JSON report (as reportJson writes it) read back; throws json::ParseError (line, column) for text
// that is not JSON, std::runtime_error naming what is wrong for JSON that is not a report.
BatchReport parseReportJson(const std::string& text);
BatchReport reportFromJson(const json::Json& root);

// The exit code of a batch read back from its report (--merge-reports): 2 for bad input (an error,
// or a reference of another size), else 3 for a failed comparison, else 0. A report does not say
// which errors were faults of the environment, so a merged batch never exits 1.
int batchExitCode(const BatchReport& r);
// The same, one entry at a time: the code of the entries before `j` and `j`.
int batchExitCode(int so_far, const JobResult& j);

// One entry of a JSON report read back; throws std::runtime_error naming what is wrong.
JobResult resultFromJson(const json::Json& entry);

}  // namespace sp
