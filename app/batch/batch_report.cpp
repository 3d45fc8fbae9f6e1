#include "batch/batch_report.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <stdexcept>

#include "batch/json.h"
#include "core/utf8.h"

namespace sp {

using json::Json;

namespace {

std::string num(double v, const char* fmt = "%.6g") {
    if (!std::isfinite(v)) return "0";  // XML attributes: a number a reader can take
    char buf[32];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

// XML 1.0 text: well-formed UTF-8 (core/utf8.h), the five entities, control characters other than tab
// and newlines dropped, and U+FFFE and U+FFFF (no XML character) dropped.
std::string xml(const std::string& text) {
    const std::string s = validUtf8(text);
    std::string out;
    for (size_t i = 0; i < s.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if (c == 0xEF && i + 2 < s.size() && static_cast<unsigned char>(s[i + 1]) == 0xBF &&
            (static_cast<unsigned char>(s[i + 2]) & 0xFE) == 0xBE) {
            i += 2;
            continue;
        }
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default:
                if (c >= 0x20 || c == '\t' || c == '\n' || c == '\r') out += char(c);
        }
    }
    return out;
}

std::string plural(int n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

const char* verdictName(CompareVerdict v) {
    switch (v) {
        case CompareVerdict::Pass: return "pass";
        case CompareVerdict::Warn: return "warn";
        case CompareVerdict::Fail: return "fail";
        case CompareVerdict::SizeMismatch: return "size_mismatch";
    }
    return "";
}

}  // namespace

const char* toString(JobStatus s) {
    switch (s) {
        case JobStatus::Ok: return "ok";
        case JobStatus::Failed: return "failed";
        case JobStatus::Error: return "error";
    }
    return "";
}

int BatchReport::count(JobStatus s) const {
    int n = 0;
    for (const auto& r : results) n += r.status == s;
    return n;
}

ReportSummary summarize(const BatchReport& r) {
    return ReportSummary{r.results.size(), r.count(JobStatus::Ok), r.count(JobStatus::Failed), r.count(JobStatus::Error),
                         r.seconds};
}

void ReportSummary::add(const JobResult& j) {
    ++rendered;
    ok += j.status == JobStatus::Ok;
    failed += j.status == JobStatus::Failed;
    errors += j.status == JobStatus::Error;
}

std::string summaryLine(const ReportSummary& s) {
    char secs[32];
    std::snprintf(secs, sizeof secs, s.seconds < 1e7 ? "%.1f" : "%.3g", s.seconds);
    return std::to_string(s.rendered) + " rendered, " + std::to_string(s.ok) + " ok, " +
           plural(s.failed, "failed comparison", "failed comparisons") + ", " + plural(s.errors, "error", "errors") +
           " in " + secs + " s";
}

std::string summaryLine(const BatchReport& r) { return summaryLine(summarize(r)); }

namespace {

Json resultJson(const JobResult& j) {
    Json o = {{"name", j.name}, {"preset", j.preset}, {"status", toString(j.status)},
              {"seconds", json::rounded(j.seconds, "%.4f")}, {"output", j.output.empty() ? Json() : Json(j.output)},
              {"message", j.message}};
    if (j.status == JobStatus::Error) o["error"] = j.message;
    if (!j.reference.empty()) o["reference"] = j.reference;
    if (j.compare) {
        const CompareResult& c = *j.compare;
        o["compare"] = {{"verdict", verdictName(c.verdict)},
                        {"width", c.width},
                        {"height", c.height},
                        {"reference_width", c.ref_width},
                        {"reference_height", c.ref_height},
                        {"max_diff", c.max_diff},
                        {"mean_diff", json::rounded(c.mean_diff, "%.6g")},
                        {"failing_pixels", c.failing},
                        {"failing_percent", json::rounded(c.failingPercent(), "%.6g")},
                        {"warning_pixels", c.warning},
                        {"pixels", c.pixels},
                        {"worst", c.worst_x < 0 ? Json() : Json{{"x", c.worst_x}, {"y", c.worst_y}}},
                        {"warning", j.warning}};
    }
    if (!j.diff.empty()) o["diff"] = j.diff;
    if (j.index >= 0) o["index"] = j.index;
    if (j.reference_updated) o["reference_updated"] = true;
    if (j.score >= 0.0) {
        o["score"] = json::rounded(j.score, "%.6g");
        o["max_score"] = json::rounded(j.max_score, "%.6g");
    }
    return o;
}

}  // namespace

namespace {

// The report's members before its results: what the whole batch says.
Json reportHead(const ReportSummary& s, const std::optional<CompareThresholds>& thresholds) {
    Json o = {{"tool", "shader-playground"},
              {"summary",
               {{"rendered", s.rendered},
                {"ok", s.ok},
                {"failed", s.failed},
                {"errors", s.errors},
                {"seconds", json::rounded(s.seconds, "%.6g")},
                {"line", summaryLine(s)}}}};
    if (thresholds)
        o["thresholds"] = {{"fail", json::rounded(thresholds->fail, "%.6g")},
                           {"fail_percent", json::rounded(thresholds->fail_percent, "%.6g")},
                           {"warn", json::rounded(thresholds->warnThreshold(), "%.6g")},
                           {"warn_percent", json::rounded(thresholds->warn_percent, "%.6g")}};
    return o;
}

std::string junitCounts(const ReportSummary& s) {
    return "tests=\"" + std::to_string(s.rendered) + "\" failures=\"" + std::to_string(s.failed) + "\" errors=\"" +
           std::to_string(s.errors) + "\" time=\"" + num(s.seconds, "%.3f") + "\"";
}

std::string junitTestcase(const JobResult& j) {
    // classname: the preset's folder, dotted as JUnit's packages are; name: its file name.
    std::string folder, file = j.name;
    if (size_t slash = j.name.rfind('/'); slash != std::string::npos) {
        folder = j.name.substr(0, slash);
        file = j.name.substr(slash + 1);
    }
    // "./sub" and "/abs/sub" (presets named by --list or --preset) as "sub" and "abs.sub".
    while (!folder.empty() && (folder.front() == '/' || folder.front() == '.')) folder.erase(0, 1);
    for (char& c : folder)
        if (c == '/') c = '.';
    std::string o = "    <testcase classname=\"" + xml(folder.empty() ? "presets" : "presets." + folder) + "\" name=\"" +
                    xml(file) + "\" file=\"" + xml(j.preset) + "\" time=\"" + num(j.seconds, "%.4f") + "\"";
    std::string body;
    if (j.status == JobStatus::Failed)
        body += "      <failure type=\"comparison\" message=\"" + xml(j.message) + "\">" + xml(j.message) +
                (j.diff.empty() ? "" : "\ndiff: " + xml(j.diff)) + "</failure>\n";
    if (j.status == JobStatus::Error)
        body += "      <error type=\"error\" message=\"" + xml(j.message) + "\">" + xml(j.message) + "</error>\n";
    std::string out;
    if (!j.output.empty()) out += "output: " + j.output + "\n";
    if (j.status == JobStatus::Ok && !j.message.empty()) out += j.message + "\n";
    if (j.score >= 0.0) out += "score: " + num(j.score) + " / " + num(j.max_score) + "\n";
    if (!out.empty()) body += "      <system-out>" + xml(out) + "</system-out>\n";
    o += body.empty() ? "/>\n" : ">\n" + body + "    </testcase>\n";
    return o;
}

constexpr size_t kResultsColumn = 13;  // `  "results": ` before the array

}  // namespace

Json reportValue(const BatchReport& r) {
    Json o = reportHead(summarize(r), r.thresholds);
    Json results = Json::array();
    for (const JobResult& j : r.results) results.push_back(resultJson(j));
    o["results"] = std::move(results);
    return o;
}

ReportWriter::ReportWriter(bool junit, const ReportSummary& summary, const std::optional<CompareThresholds>& thresholds,
                           Sink sink)
    : junit_(junit), sink_(std::move(sink)) {
    if (junit_) {
        char stamp[32] = "";
        const std::time_t now = std::time(nullptr);
        std::tm utc{};
        if (gmtime_r(&now, &utc)) std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", &utc);
        const std::string counts = junitCounts(summary);
        sink_("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"shader-playground\" " + counts +
              ">\n  <testsuite name=\"shader-playground\" " + counts + " skipped=\"0\" timestamp=\"" + stamp + "\">\n");
        return;
    }
    // The head is never one line (its summary line alone is too long): it ends in "\n}", where the
    // results go instead.
    std::string head = json::write(reportHead(summary, thresholds));
    head.resize(head.size() - 2);
    sink_(head + ",\n  \"results\": ");
}

// JSON: the results array on one line while it fits there, as json::write would put it; from the
// entry that does not fit on, one entry a line.
void ReportWriter::add(const JobResult& j) {
    if (junit_) return sink_(junitTestcase(j));
    Json entry = resultJson(j);
    if (inline_) {
        pending_.push_back(std::move(entry));
        if (json::fitsOnOneLine(pending_, kResultsColumn)) return;
        inline_ = false;
        std::string text = "[\n";
        for (size_t k = 0; k < pending_.size(); ++k) text += (k ? ",\n    " : "    ") + json::writeAt(pending_[k], 4, 4);
        pending_ = Json::array();
        return sink_(text);
    }
    sink_(",\n    " + json::writeAt(entry, 4, 4));
}

void ReportWriter::finish() {
    if (junit_) return sink_("  </testsuite>\n</testsuites>\n");
    sink_((inline_ ? json::writeAt(pending_, 2, kResultsColumn) : std::string("\n  ]")) + "\n}\n");
}

namespace {
std::string writeWhole(bool junit, const BatchReport& r) {
    std::string out;
    ReportWriter w(junit, summarize(r), r.thresholds, [&](std::string_view part) { out += part; });
    for (const JobResult& j : r.results) w.add(j);
    w.finish();
    return out;
}
}  // namespace

std::string reportJson(const BatchReport& r) { return writeWhole(false, r); }

std::string reportJunitXml(const BatchReport& r) { return writeWhole(true, r); }

namespace {
bool endsWith(const std::string& s, const std::string& tail) {
    if (s.size() < tail.size()) return false;
    for (size_t i = 0; i < tail.size(); ++i)
        if (std::tolower((unsigned char)s[s.size() - tail.size() + i]) != tail[i]) return false;
    return true;
}
}  // namespace

std::string reportFor(const std::string& path, const BatchReport& r) {
    return endsWith(path, ".xml") ? reportJunitXml(r) : reportJson(r);
}

bool isJunitReportPath(const std::string& path) { return endsWith(path, ".xml"); }

bool isReportPath(const std::string& path) { return endsWith(path, ".xml") || endsWith(path, ".json"); }

namespace {

std::string textOf(const Json& o, const char* key) {
    const auto it = o.find(key);
    return it != o.end() && it->is_string() ? it->get<std::string>() : std::string();
}

double numberOf(const Json& o, const char* key, double fallback) {
    const auto it = o.find(key);
    return it != o.end() && it->is_number() ? it->get<double>() : fallback;
}

// A duration a report states: finite, 0 to 10^7 s (115 days); anything else is not one this program wrote.
double secondsOf(const Json& o, const std::string& where) {
    const double s = numberOf(o, "seconds", 0.0);
    if (!(s >= 0.0 && s <= 1e7))
        throw std::runtime_error(where + ": \"seconds\": " + json::write(json::number(s)) +
                                 " is not a duration of a render (0 to 10000000 s)");
    return s;
}

bool flagOf(const Json& o, const char* key) {
    const auto it = o.find(key);
    return it != o.end() && it->is_boolean() && it->get<bool>();
}

CompareResult compareFromJson(const Json& c) {
    CompareResult cr;
    const std::string verdict = textOf(c, "verdict");
    cr.verdict = verdict == "fail"            ? CompareVerdict::Fail
                 : verdict == "warn"          ? CompareVerdict::Warn
                 : verdict == "size_mismatch" ? CompareVerdict::SizeMismatch
                                              : CompareVerdict::Pass;
    cr.width = int(numberOf(c, "width", 0));
    cr.height = int(numberOf(c, "height", 0));
    cr.ref_width = int(numberOf(c, "reference_width", 0));
    cr.ref_height = int(numberOf(c, "reference_height", 0));
    cr.max_diff = int(numberOf(c, "max_diff", 0));
    cr.mean_diff = numberOf(c, "mean_diff", 0);
    cr.failing = (long long)numberOf(c, "failing_pixels", 0);
    cr.warning = (long long)numberOf(c, "warning_pixels", 0);
    cr.pixels = (long long)numberOf(c, "pixels", 0);
    if (const auto w = c.find("worst"); w != c.end() && w->is_object()) {
        cr.worst_x = int(numberOf(*w, "x", -1));
        cr.worst_y = int(numberOf(*w, "y", -1));
    }
    return cr;
}

}  // namespace

JobResult resultFromJson(const Json& e) {
    if (!e.is_object()) throw std::runtime_error("a \"results\" entry is not an object");
    JobResult j;
    j.name = textOf(e, "name");
    j.preset = textOf(e, "preset");
    const std::string status = textOf(e, "status");
    if (status == "ok") j.status = JobStatus::Ok;
    else if (status == "failed") j.status = JobStatus::Failed;
    else if (status == "error") j.status = JobStatus::Error;
    else throw std::runtime_error("entry \"" + j.name + "\": status \"" + status + "\" is not ok, failed or error");
    j.message = textOf(e, "message");
    j.output = textOf(e, "output");
    j.seconds = secondsOf(e, "entry \"" + j.name + "\"");
    const double index = numberOf(e, "index", -1.0);
    if (index >= 0.0 && index < 1e12 && index == std::floor(index)) j.index = (long long)index;
    j.reference = textOf(e, "reference");
    j.diff = textOf(e, "diff");
    j.score = numberOf(e, "score", -1.0);
    j.max_score = numberOf(e, "max_score", 0.0);
    if (const auto c = e.find("compare"); c != e.end() && c->is_object()) {
        j.compare = compareFromJson(*c);
        j.warning = flagOf(*c, "warning");
    }
    j.reference_updated = flagOf(e, "reference_updated");
    return j;
}

BatchReport reportFromJson(const json::Json& root) {
    const auto results = root.is_object() ? root.find("results") : root.end();
    if (results == root.end() || !results->is_array())
        throw std::runtime_error("not a playground report: no \"results\" array");
    BatchReport r;
    if (const auto s = root.find("summary"); s != root.end() && s->is_object()) r.seconds = secondsOf(*s, "summary");
    if (const auto t = root.find("thresholds"); t != root.end() && t->is_object()) {
        CompareThresholds th;
        th.fail = numberOf(*t, "fail", th.fail);
        th.fail_percent = numberOf(*t, "fail_percent", th.fail_percent);
        th.warn = numberOf(*t, "warn", th.fail);
        th.warn_percent = numberOf(*t, "warn_percent", th.warn_percent);
        r.thresholds = th;
    }
    for (const Json& e : *results) r.results.push_back(resultFromJson(e));
    return r;
}

BatchReport parseReportJson(const std::string& text) { return reportFromJson(json::parse(text)); }

int batchExitCode(const BatchReport& r) {
    int code = 0;
    for (const JobResult& j : r.results) code = batchExitCode(code, j);
    return code;
}

int batchExitCode(int so_far, const JobResult& j) {
    // A reference of another size is a failed comparison in the report, and bad input to the exit code.
    if (so_far == 2 || j.status == JobStatus::Error || (j.compare && j.compare->verdict == CompareVerdict::SizeMismatch))
        return 2;
    return j.status == JobStatus::Failed ? 3 : so_far;
}

}  // namespace sp
