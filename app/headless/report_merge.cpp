#include "headless/report_merge.h"

#include <algorithm>
#include <cstdint>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "batch/batch_report.h"
#include "batch/json.h"
#include "core/atomic_file.h"
#include "core/bounded_read.h"
#include "core/exit_codes.h"
#include "core/program_name.h"
#include "headless/preset_render.h"
#include "headless/run_inputs.h"

namespace sp {

namespace {

// Where one entry's text lies, in which report, and its place in the whole batch (for the order).
struct EntrySpan {
    uint64_t begin = 0;
    uint32_t length = 0;
    uint32_t input = 0;  // which report
    long long index = -1;
};

struct MergeInput {
    std::string text;
    BatchReport head;  // its summary and thresholds; no results
};

// Reads and checks report `path`, appending its entries' places to `spans`; `summary` and `code`
// count them. Throws json::ParseError or std::runtime_error, with the entry's line and column.
MergeInput readReport(const std::string& path, uint32_t input, std::vector<EntrySpan>& spans, ReportSummary& summary,
                      int& code) {
    MergeInput in;
    in.text = readRegularFile(path, size_t(256) << 20);
    const json::Json root = json::parseStreamingArray(in.text, "results", [&](json::Json&& e, size_t begin, size_t end) {
        try {
            const JobResult j = resultFromJson(e);
            summary.add(j);
            code = batchExitCode(code, j);
            spans.push_back(EntrySpan{begin, uint32_t(end - begin), input, j.index});
        } catch (const std::runtime_error& err) {
            const auto [line, column] = json::lineColumn(in.text, begin);
            throw json::ParseError(line, column, err.what());
        }
    });
    in.head = reportFromJson(root);
    return in;
}

// The entries back in the order of the whole batch (each says its place), as one run writes them;
// when some do not say it, in the order given.
void sortByPlace(std::vector<EntrySpan>& spans) {
    if (std::all_of(spans.begin(), spans.end(), [](const EntrySpan& s) { return s.index >= 0; }))
        std::stable_sort(spans.begin(), spans.end(), [](const EntrySpan& a, const EntrySpan& b) { return a.index < b.index; });
}

void writeMerged(const std::vector<MergeInput>& inputs, const std::vector<EntrySpan>& spans, const ReportSummary& summary,
                 const std::optional<CompareThresholds>& thresholds, bool junit, const ReportWriter::Sink& sink) {
    ReportWriter writer(junit, summary, thresholds, sink);
    for (const EntrySpan& s : spans)
        writer.add(resultFromJson(json::parse(std::string_view(inputs[s.input].text).substr(s.begin, s.length))));
    writer.finish();
}

}  // namespace

int mergeReports(const std::vector<std::string>& paths, const std::string& report_path) {
    if (!report_path.empty() && !isReportPath(report_path)) {
        std::cerr << "--report " << report_path << ": the name must end in .json (JSON) or .xml (JUnit XML)\n";
        return kExitBadInput;
    }
    RunInputs merged_inputs;
    for (const std::string& in : paths) merged_inputs.addFile(in, "a report being merged");
    try {
        merged_inputs.check({plannedOutput("--report", report_path)});
    } catch (const BadInput& e) {
        std::cerr << programPrefix() << e.what() << "\n";
        return kExitBadInput;
    }
    std::vector<MergeInput> inputs;
    std::vector<EntrySpan> spans;
    ReportSummary summary;
    std::optional<CompareThresholds> thresholds;
    int code = kExitOk;
    for (const std::string& path : paths) {
        try {
            inputs.push_back(readReport(path, uint32_t(inputs.size()), spans, summary, code));
            summary.seconds += inputs.back().head.seconds;  // machine time: the shards' own times added
            if (!thresholds) thresholds = inputs.back().head.thresholds;
        } catch (const json::ParseError& e) {
            std::cerr << "--merge-reports " << path << ":" << e.line << ":" << e.column << ": " << e.reason << "\n";
            return kExitBadInput;
        } catch (const std::exception& e) {
            std::cerr << "--merge-reports " << path << ": " << e.what() << "\n";
            return kExitBadInput;
        }
    }
    sortByPlace(spans);
    const bool junit = isJunitReportPath(report_path);
    if (report_path.empty()) {
        writeMerged(inputs, spans, summary, thresholds, false, [](std::string_view part) { std::cout << part; });
        std::cerr << summaryLine(summary) << "\n";
        return code;
    }
    try {
        AtomicFileWriter out(report_path);
        writeMerged(inputs, spans, summary, thresholds, junit, [&](std::string_view part) { out.write(part); });
        out.commit();
    } catch (const WriteFailed& e) {
        std::cerr << "--report " << e.what() << "\n";
        return kExitEnvironment;
    } catch (const std::exception& e) {
        std::cerr << "--report " << e.what() << "\n";
        return kExitBadInput;
    }
    std::cout << summaryLine(summary) << "\n";
    return code;
}

}  // namespace sp
