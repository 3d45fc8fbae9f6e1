#include "batch/batch_report.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <stdexcept>

#include "batch/json_text.h"
#include "batch/json_value.h"

namespace sp {

using json::quoted;

namespace {

std::string num(double v, const char* fmt = "%.6g") {
    if (!std::isfinite(v)) return "null";
    char buf[32];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

// XML 1.0 text: the five entities, and control characters other than tab and newlines dropped.
std::string xml(const std::string& s) {
    std::string out;
    for (unsigned char c : s) {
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

std::string summaryLine(const BatchReport& r) {
    char secs[32];
    std::snprintf(secs, sizeof secs, "%.1f", r.seconds);
    return std::to_string(r.results.size()) + " rendered, " + std::to_string(r.count(JobStatus::Ok)) + " ok, " +
           plural(r.count(JobStatus::Failed), "failed comparison", "failed comparisons") + ", " +
           plural(r.count(JobStatus::Error), "error", "errors") + " in " + secs + " s";
}

std::string reportJson(const BatchReport& r) {
    std::string o = "{\n  \"tool\": \"shader-playground\",\n";
    o += "  \"summary\": {\"rendered\": " + std::to_string(r.results.size()) +
         ", \"ok\": " + std::to_string(r.count(JobStatus::Ok)) +
         ", \"failed\": " + std::to_string(r.count(JobStatus::Failed)) +
         ", \"errors\": " + std::to_string(r.count(JobStatus::Error)) + ", \"seconds\": " + num(r.seconds) +
         ", \"line\": " + quoted(summaryLine(r)) + "},\n";
    if (r.thresholds)
        o += "  \"thresholds\": {\"fail\": " + num(r.thresholds->fail) +
             ", \"fail_percent\": " + num(r.thresholds->fail_percent) +
             ", \"warn\": " + num(r.thresholds->warnThreshold()) +
             ", \"warn_percent\": " + num(r.thresholds->warn_percent) + "},\n";
    o += "  \"results\": [";
    for (size_t i = 0; i < r.results.size(); ++i) {
        const JobResult& j = r.results[i];
        o += i ? ",\n    {" : "\n    {";
        o += "\"name\": " + quoted(j.name) + ", \"preset\": " + quoted(j.preset) +
             ", \"status\": " + quoted(toString(j.status)) + ", \"seconds\": " + num(j.seconds, "%.4f") +
             ", \"output\": " + (j.output.empty() ? std::string("null") : quoted(j.output)) +
             ", \"message\": " + quoted(j.message);
        if (j.status == JobStatus::Error) o += ", \"error\": " + quoted(j.message);
        if (!j.reference.empty()) o += ", \"reference\": " + quoted(j.reference);
        if (j.compare) {
            const CompareResult& c = *j.compare;
            o += ", \"compare\": {\"verdict\": " + quoted(verdictName(c.verdict)) +
                 ", \"width\": " + std::to_string(c.width) + ", \"height\": " + std::to_string(c.height) +
                 ", \"reference_width\": " + std::to_string(c.ref_width) +
                 ", \"reference_height\": " + std::to_string(c.ref_height) +
                 ", \"max_diff\": " + std::to_string(c.max_diff) + ", \"mean_diff\": " + num(c.mean_diff) +
                 ", \"failing_pixels\": " + std::to_string(c.failing) +
                 ", \"failing_percent\": " + num(c.failingPercent()) +
                 ", \"warning_pixels\": " + std::to_string(c.warning) + ", \"pixels\": " + std::to_string(c.pixels) +
                 ", \"worst\": " +
                 (c.worst_x < 0 ? std::string("null")
                                : "{\"x\": " + std::to_string(c.worst_x) + ", \"y\": " + std::to_string(c.worst_y) + "}") +
                 ", \"warning\": " + (j.warning ? "true" : "false") + "}";
        }
        if (!j.diff.empty()) o += ", \"diff\": " + quoted(j.diff);
        if (j.reference_updated) o += ", \"reference_updated\": true";
        if (j.score >= 0.0) o += ", \"score\": " + num(j.score) + ", \"max_score\": " + num(j.max_score);
        o += "}";
    }
    o += r.results.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return o;
}

std::string reportJunitXml(const BatchReport& r) {
    const int failures = r.count(JobStatus::Failed), errors = r.count(JobStatus::Error);
    const std::string counts = "tests=\"" + std::to_string(r.results.size()) + "\" failures=\"" +
                               std::to_string(failures) + "\" errors=\"" + std::to_string(errors) + "\" time=\"" +
                               num(r.seconds, "%.3f") + "\"";
    char stamp[32] = "";
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    if (gmtime_r(&now, &utc)) std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", &utc);
    std::string o = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    o += "<testsuites name=\"shader-playground\" " + counts + ">\n";
    o += "  <testsuite name=\"shader-playground\" " + counts + " skipped=\"0\" timestamp=\"" + stamp + "\">\n";
    for (const JobResult& j : r.results) {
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
        o += "    <testcase classname=\"" + xml(folder.empty() ? "presets" : "presets." + folder) + "\" name=\"" +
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
    }
    o += "  </testsuite>\n</testsuites>\n";
    return o;
}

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

bool isReportPath(const std::string& path) { return endsWith(path, ".xml") || endsWith(path, ".json"); }

BatchReport parseReportJson(const std::string& text) {
    const json::Value root = json::parse(text);
    const json::Value* results = root.get("results");
    if (!results || !results->isArray()) throw std::runtime_error("not a playground report: no \"results\" array");
    BatchReport r;
    if (const json::Value* s = root.get("summary"))
        if (const json::Value* secs = s->get("seconds"); secs && secs->type == json::Value::Type::Number)
            r.seconds = secs->number;
    auto text_of = [](const json::Value& o, const char* key) {
        const json::Value* v = o.get(key);
        return v && v->type == json::Value::Type::String ? v->string : std::string();
    };
    auto number_of = [](const json::Value& o, const char* key, double fallback) {
        const json::Value* v = o.get(key);
        return v && v->type == json::Value::Type::Number ? v->number : fallback;
    };
    for (const json::Value& e : results->array) {
        if (!e.isObject()) throw std::runtime_error("a \"results\" entry is not an object");
        JobResult j;
        j.name = text_of(e, "name");
        j.preset = text_of(e, "preset");
        const std::string status = text_of(e, "status");
        if (status == "ok") j.status = JobStatus::Ok;
        else if (status == "failed") j.status = JobStatus::Failed;
        else if (status == "error") j.status = JobStatus::Error;
        else throw std::runtime_error("entry \"" + j.name + "\": status \"" + status + "\" is not ok, failed or error");
        j.message = text_of(e, "message");
        j.output = text_of(e, "output");
        j.seconds = number_of(e, "seconds", 0.0);
        j.reference = text_of(e, "reference");
        j.diff = text_of(e, "diff");
        j.score = number_of(e, "score", -1.0);
        j.max_score = number_of(e, "max_score", 0.0);
        if (const json::Value* c = e.get("compare"); c && c->isObject()) {
            CompareResult cr;
            const std::string verdict = text_of(*c, "verdict");
            cr.verdict = verdict == "fail"            ? CompareVerdict::Fail
                         : verdict == "warn"          ? CompareVerdict::Warn
                         : verdict == "size_mismatch" ? CompareVerdict::SizeMismatch
                                                      : CompareVerdict::Pass;
            cr.width = int(number_of(*c, "width", 0));
            cr.height = int(number_of(*c, "height", 0));
            cr.ref_width = int(number_of(*c, "reference_width", 0));
            cr.ref_height = int(number_of(*c, "reference_height", 0));
            cr.max_diff = int(number_of(*c, "max_diff", 0));
            cr.mean_diff = number_of(*c, "mean_diff", 0);
            cr.failing = (long long)number_of(*c, "failing_pixels", 0);
            cr.warning = (long long)number_of(*c, "warning_pixels", 0);
            cr.pixels = (long long)number_of(*c, "pixels", 0);
            if (const json::Value* w = c->get("worst"); w && w->isObject()) {
                cr.worst_x = int(number_of(*w, "x", -1));
                cr.worst_y = int(number_of(*w, "y", -1));
            }
            if (const json::Value* w = c->get("warning"); w && w->type == json::Value::Type::Bool) j.warning = w->boolean;
            j.compare = cr;
        }
        if (const json::Value* u = e.get("reference_updated"); u && u->type == json::Value::Type::Bool)
            j.reference_updated = u->boolean;
        r.results.push_back(std::move(j));
    }
    return r;
}

int batchExitCode(const BatchReport& r) {
    if (r.count(JobStatus::Error)) return 2;
    // A reference of another size is a failed comparison in the report, and bad input to the exit code.
    for (const JobResult& j : r.results)
        if (j.compare && j.compare->verdict == CompareVerdict::SizeMismatch) return 2;
    if (r.count(JobStatus::Failed)) return 3;
    return 0;
}

}  // namespace sp
