#include "headless/headless_runner.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <future>
#include <iostream>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "batch/batch_report.h"
#include "batch/json.h"
#include "core/atomic_file.h"
#include "core/bounded_read.h"
#include "core/private_folder.h"
#include "core/program_name.h"
#include "core/watchdog.h"
#include "headless/output_files.h"
#include "headless/preset_render.h"
#include "headless/run_inputs.h"
#include "headless/video_pipe.h"
#include "io/png_writer.h"
#include "platform/egl_context.h"
#include "scene/preset_merge.h"

namespace sp {

namespace fs = std::filesystem;

std::optional<std::pair<int, int>> parsePixel(const std::string& text) {
    const size_t comma = text.find(',');
    if (comma == std::string::npos || comma == 0 || comma + 1 >= text.size() || text.size() > 32) return std::nullopt;
    auto integer = [](const std::string& s) -> std::optional<int> {
        int v = 0;
        for (char c : s) {
            if (c < '0' || c > '9' || v > 100000000) return std::nullopt;
            v = v * 10 + (c - '0');
        }
        return v;
    };
    auto x = integer(text.substr(0, comma)), y = integer(text.substr(comma + 1));
    if (!x || !y) return std::nullopt;
    return std::make_pair(*x, *y);
}

int printGlInfo() {
    try {
        EglContext context;
        std::cout << context.description() << std::endl;
        return kExitOk;
    } catch (const EnvironmentError& e) {
        std::cerr << programPrefix() << e.what() << "\n";
        return kExitEnvironment;
    }
}

std::string glRendererName() {
    try {
        return EglContext().description();
    } catch (const std::exception&) {
        return "";
    }
}

namespace {
// --save-preset: the scene as loaded, through the writer the window's Ctrl+S uses.
int savePresetOnly(const HeadlessOptions& opt) {
    try {
        const Scene scene = loadHeadlessScene(opt, opt.preset);
        removeStaleTemporaries(fs::path(opt.save_preset).parent_path().string());
        // Over an existing preset only what changed is rewritten; its comments stay (scene/preset_merge.h).
        const PresetSave saved = savePresetKeepingLayout(scene, opt.save_preset);
        if (!saved.note.empty()) std::cerr << programPrefix() << saved.note << "\n";
        return kExitOk;
    } catch (const PresetError& e) {
        std::cerr << e.what() << "\n";
    } catch (const WriteRefused& e) {
        std::cerr << "--save-preset " << e.what() << "\n";
    } catch (const std::exception& e) {
        std::cerr << "--save-preset " << opt.save_preset << ": " << e.what() << "\n";
    }
    return kExitBadInput;
}
}  // namespace


namespace {

// One preset of the run and where its files go.
struct Job {
    PresetJob preset;
    OutputRequest outputs;
};

bool dataOnStdout(const HeadlessOptions& opt) { return opt.out == "-" || !opt.probes.empty() || opt.mesh_info; }

// The jobs of the run, with each one's output, reference and diff paths. Throws BadInput or
// BatchInputError for options that do not fit together.
std::vector<Job> planJobs(const HeadlessOptions& opt, bool batch) {
    std::vector<Job> jobs;
    auto request = [&]() {
        OutputRequest r;
        r.thresholds = opt.thresholds;
        r.update_reference = opt.update_references;
        return r;
    };
    if (!batch) {
        Job j;
        j.preset = {opt.preset, opt.preset, fs::path(opt.preset).stem().string()};
        j.outputs = request();
        j.outputs.out = opt.out;
        j.outputs.reference = opt.compare;
        j.outputs.diff = opt.diff;
        if (opt.mesh_info && !opt.mesh_info_with_image) j.outputs.out.clear();
        jobs.push_back(j);
        return jobs;
    }
    std::vector<PresetJob> presets = collectPresetJobs(opt.all_dir, opt.presets, opt.lists);
    if (presets.empty()) throw BatchInputError("no presets to render: --list named none");
    for (size_t k = 0; k < presets.size(); ++k) presets[k].index = (long long)k;
    if (opt.shard) presets = shardJobs(presets, *opt.shard);
    std::set<std::string> outputs;
    for (const PresetJob& p : presets) {
        Job j;
        j.preset = p;
        j.outputs = request();
        if (!opt.out_dir.empty()) {
            j.outputs.out = (fs::path(opt.out_dir) / p.rel).string() + ".png";
            if (!outputs.insert(j.outputs.out).second)
                throw BatchInputError(p.preset + ": another preset of the batch also writes " + j.outputs.out +
                                      " (two presets of one file name: render them with --all DIR)");
        }
        if (!opt.compare_dir.empty()) j.outputs.reference = (fs::path(opt.compare_dir) / p.rel).string() + ".png";
        if (!opt.diff.empty()) {
            j.outputs.diff = (fs::path(opt.diff) / p.rel).string() + ".png";
            j.outputs.diff_only_when_different = true;
        }
        jobs.push_back(j);
    }
    return jobs;
}

// Prints and writes what the run found: the summary line always, the report when asked.
class RunReport {
public:
    RunReport(const HeadlessOptions& opt, std::ostream& progress, size_t total)
        : opt_(opt), progress_(progress), total_(total), start_(std::chrono::steady_clock::now()) {
        if (!opt.compare.empty() || !opt.compare_dir.empty()) report_.thresholds = opt.thresholds;
    }

    void add(JobResult r, int code) {
        std::lock_guard<std::timed_mutex> lock(mutex_);
        if (total_ > 1) {
            progress_ << "[" << (report_.results.size() + 1) << "/" << total_ << "] " << r.preset << " -> "
                      << (r.status == JobStatus::Error    ? std::string("FAILED")
                          : r.status == JobStatus::Failed ? "FAILED comparison: " + r.message
                          : r.output.empty()              ? std::string(toString(r.status))
                                                          : r.output)
                      << " (" << int(r.seconds * 1000.0) << " ms)" << std::endl;
        } else if (!r.message.empty() && r.status != JobStatus::Error) {
            progress_ << r.preset << ": " << r.message << std::endl;
        }
        if (r.warning) std::cerr << r.preset << ": warning: " << r.message << "\n";
        report_.results.push_back(std::move(r));
        // Environment faults outrank bad input, which outranks a failed comparison.
        if (rank(code) > rank(worst_)) worst_ = code;
    }

    // The summary line and the report file; the exit code.
    int finish() {
        std::lock_guard<std::timed_mutex> lock(mutex_);
        return finishLocked();
    }

    // From the watchdog's thread, before the batch restarts after job `current` timed out: the entries so
    // far (waiting up to 2 s for the one being written), that job's error, the exit code and the time,
    // for the restarted process to go on from (restoreState). False when they could not be written.
    bool saveState(size_t current, const Job& job, const std::string& message, const std::string& path) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
        for (;;) {
            if (!mutex_.try_lock_for(std::chrono::milliseconds(100))) return false;
            if (report_.results.size() >= current || std::chrono::steady_clock::now() > deadline) break;
            mutex_.unlock();
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        std::lock_guard<std::timed_mutex> lock(mutex_, std::adopt_lock);
        if (report_.results.size() != current) return false;
        JobResult r;
        r.preset = job.preset.preset;
        r.name = job.preset.name;
        r.index = job.preset.index;
        r.status = JobStatus::Error;
        r.message = message;
        BatchReport state = report_;
        state.results.push_back(r);
        state.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        const int worst = rank(kExitBadInput) > rank(worst_) ? int(kExitBadInput) : worst_;
        try {
            writeFileAtomically(path, json::write({{"worst", worst}, {"report", reportValue(state)}}) + "\n");
        } catch (const std::exception&) {
            return false;
        }
        progress_ << "[" << (current + 1) << "/" << total_ << "] " << job.preset.preset << " -> FAILED (timed out)"
                  << std::endl;
        return true;
    }

    // In the restarted process: the entries, exit code and time saved above. Returns how many jobs they cover.
    size_t restoreState(const std::string& path) {
        const json::Json v = json::parse(readRegularFile(path, size_t(256) << 20));
        const auto report = v.is_object() ? v.find("report") : v.end();
        const auto worst = v.is_object() ? v.find("worst") : v.end();
        if (report == v.end() || worst == v.end() || !worst->is_number_integer())
            throw std::runtime_error("--resume-state " + path + ": not a saved batch");
        BatchReport saved = reportFromJson(*report);
        std::lock_guard<std::timed_mutex> lock(mutex_);
        report_.results = std::move(saved.results);
        worst_ = worst->get<int>();
        start_ -= std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(saved.seconds));
        return report_.results.size();
    }

    // From the watchdog's thread: the job under way timed out and the process ends.
    // Every preset not reported yet is in the report as an error: the one under way with `message`,
    // those after it as not rendered, so that the report still names the whole set.
    void finishAtTimeout(const std::vector<Job>& jobs, size_t current, const std::string& message) {
        if (!mutex_.try_lock_for(std::chrono::seconds(2))) return;
        std::set<std::string> reported;
        for (const JobResult& r : report_.results) reported.insert(r.preset);
        for (size_t i = 0; i < jobs.size(); ++i) {
            if (reported.count(jobs[i].preset.preset)) continue;
            JobResult r;
            r.preset = jobs[i].preset.preset;
            r.name = jobs[i].preset.name;
            r.index = jobs[i].preset.index;
            r.status = JobStatus::Error;
            r.message = i == current ? message
                                     : "not rendered: the batch ended when " + jobs[current].preset.preset + " timed out";
            report_.results.push_back(r);
        }
        if (rank(kExitBadInput) > rank(worst_)) worst_ = kExitBadInput;
        finishLocked();
    }

private:
    static int rank(int code) {
        return code == kExitEnvironment ? 3 : code == kExitBadInput ? 2 : code == kExitCompareFailed ? 1 : 0;
    }

    int finishLocked() {
        report_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        progress_ << summaryLine(report_) << std::endl;
        if (!opt_.report.empty()) {
            try {
                fs::path parent = fs::path(opt_.report).parent_path();
                std::error_code ec;
                if (!parent.empty()) fs::create_directories(parent, ec);
                writeFileAtomically(opt_.report, reportFor(opt_.report, report_));
            } catch (const std::exception& e) {
                std::cerr << "--report " << e.what() << "\n";
                if (rank(kExitBadInput) > rank(worst_)) worst_ = kExitBadInput;
            }
        }
        return worst_;
    }

    const HeadlessOptions& opt_;
    std::ostream& progress_;
    size_t total_;
    std::chrono::steady_clock::time_point start_;
    std::timed_mutex mutex_;
    BatchReport report_;
    int worst_ = kExitOk;
};

// The frames the run draws of a preset.
FrameRange frameRange(const HeadlessOptions& opt, bool sequence) {
    if (opt.frame >= 0) return {opt.frame, opt.frame, false};
    if (!sequence) return {0, std::max(opt.frames, 1) - 1, false};
    return {0, opt.frames > 0 ? opt.frames - 1 : FrameRange::kAnimationEnd, true};
}

}  // namespace

bool isBatch(const HeadlessOptions& opt) {
    return !opt.all_dir.empty() || opt.presets.size() > 1 || !opt.lists.empty() || !opt.out_dir.empty() ||
           !opt.compare_dir.empty() || opt.shard.has_value();
}

namespace {

// The files every job reads that the options and presets name (headless/run_inputs.h): the presets, the
// references, and the shaders, models and textures the presets name. A preset that does not load adds
// only itself: its render reports why.
RunInputs knownInputs(const HeadlessOptions& opt, const std::vector<Job>& jobs, const ResourceDirs& dirs) {
    RunInputs inputs;
    const bool replacing = opt.update_references;  // the references are outputs then
    if (!replacing) inputs.addFolder(opt.compare_dir, "the reference folder (--compare-dir)");
    inputs.addFile(opt.mesh_info_source, "the model of --mesh-info");
    for (const Job& job : jobs) {
        inputs.addFile(job.preset.preset, "a preset");
        if (!replacing) inputs.addFile(job.outputs.reference, "the reference (--compare)");
        if (job.preset.preset.empty()) continue;
        try {
            inputs.addSceneFiles(loadHeadlessScene(opt, job.preset.preset), presetFolder(job.preset.preset), dirs.assets);
        } catch (const std::exception&) {
        }
    }
    return inputs;
}

// Every file the run writes (a sequence's frames: the first 100,000), known before it starts.
std::vector<PlannedOutput> plannedOutputs(const HeadlessOptions& opt, const std::vector<Job>& jobs, bool sequence) {
    std::vector<PlannedOutput> out;
    auto add = [&](const char* option, const std::string& path, const std::string& except = "") {
        if (!path.empty() && path != "-") out.push_back(plannedOutput(option, path, except));
    };
    for (const Job& job : jobs) {
        if (sequence && !opt.out.empty()) {
            const FrameRange frames = frameRange(opt, true);
            const int last = frames.last < 0 ? std::max(opt.frames, 1) - 1 : frames.last;
            for (int k = std::max(frames.first, 0); k <= std::min(last, 100000); ++k) add("--out", framePath(opt.out, k));
        } else {
            add("--out", job.outputs.out);
        }
        add("--diff", job.outputs.diff);
    }
    add("--video", opt.video);
    add("--report", opt.report);
    add("--save-preset", opt.save_preset, opt.preset);
    return out;
}

// The checks of the output options that need no GL, and the jobs they make: throws BadInput.
std::vector<Job> checkedJobs(const HeadlessOptions& opt, bool batch, bool sequence, const ResourceDirs& dirs,
                             RunInputs& inputs, std::vector<PlannedOutput>& outputs) {
    if (!opt.out.empty()) checkPngPath("--out", opt.out, batch ? PngPathUse::Written : PngPathUse::WrittenOrStdout);
    if (sequence && opt.out == "-") throw BadInput("--out -: a frame sequence needs a pattern such as frame_%04d.png");
    if (!opt.video.empty() && !isVideoPath(opt.video))
        throw BadInput("--video " + opt.video + ": the name must end in .mp4, .mkv, .webm or .gif");
    if (!opt.compare.empty() && opt.compare != "-") checkPngPath("--compare", opt.compare, PngPathUse::Reference);
    if (!batch && !opt.diff.empty()) checkPngPath("--diff", opt.diff, PngPathUse::Written);
    if (!opt.report.empty() && !isReportPath(opt.report))
        throw BadInput("--report " + opt.report + ": the name must end in .json (JSON) or .xml (JUnit XML)");
    if (sequence && (!opt.compare.empty() || opt.update_references))
        throw BadInput("--compare compares one image: with a frame sequence, pick one with --frame K");
    std::vector<Job> jobs = planJobs(opt, batch);
    inputs = knownInputs(opt, jobs, dirs);
    outputs = plannedOutputs(opt, jobs, sequence);
    inputs.check(outputs);
    if (batch && !opt.out_dir.empty()) {
        std::error_code ec;
        fs::create_directories(opt.out_dir, ec);
        if (ec) throw BadInput("--out-dir " + opt.out_dir + ": " + ec.message());
    }
    // Refuse a FIFO, device, folder or dangling link as --out or --video before spending a render on it.
    for (const auto& [option, path] : {std::pair<const char*, std::string>{"--out", !batch && !sequence ? opt.out : ""},
                                       {"--video", opt.video}}) {
        if (path.empty() || path == "-") continue;
        try {
            checkWritableTarget(path);
        } catch (const WriteRefused& e) {
            throw BadInput(std::string(option) + " " + e.what());
        }
    }
    return jobs;
}

// This program again, with the same arguments and --resume-state STATE (the previous one's dropped).
// Returns only when execv fails.
void restartWithState(const std::vector<std::string>& given, const std::string& state) {
    std::vector<std::string> args;
    for (size_t k = 0; k < given.size(); ++k) {
        if (given[k] == "--resume-state") {
            ++k;  // the previous restart's state
            continue;
        }
        args.push_back(given[k]);
    }
    args.insert(args.end(), {"--resume-state", state});
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::cout.flush();
    ::execv("/proc/self/exe", argv.data());
}

std::string secondsText(double s) {
    std::ostringstream out;
    out << s;
    return out.str();
}

// One headless run: its jobs rendered one after another in one context, each one's files written on a
// worker thread while the next renders, a watchdog over each.
class HeadlessRun {
public:
    HeadlessRun(const HeadlessOptions& opt, const ResourceDirs& dirs, std::vector<Job> jobs, RunInputs inputs,
                std::vector<PlannedOutput> outputs, bool batch, bool sequence)
        : opt_(opt),
          jobs_(std::move(jobs)),
          inputs_(std::move(inputs)),
          outputs_(std::move(outputs)),
          batch_(batch),
          sequence_(sequence),
          job_name_(opt.preset.empty() ? opt.mesh_info_source : opt.preset),
          run_(opt, dataOnStdout(opt) ? std::cerr : std::cout, jobs_.size()),
          renderer_(opt, dirs),
          watchdog_(kExitBadInput) {}

    // The entries before the first job from a saved state (a batch restarted after a preset that hung).
    size_t resume() {
        if (opt_.resume_state.empty()) return 0;
        const size_t first = run_.restoreState(opt_.resume_state);
        std::error_code ec;
        fs::remove(opt_.resume_state, ec);
        // The private folder the state was saved in (PrivateFolder "batch"), when it is one and empty now.
        const fs::path folder = fs::path(opt_.resume_state).parent_path();
        if (folder.filename().string().rfind("shader-playground-batch-", 0) == 0) fs::remove(folder, ec);
        return first;
    }

    int run(size_t first_job) {
        watchdog_.setLastWords([this] { timedOut(); });
        for (size_t i = first_job; i < jobs_.size(); ++i) renderJob(i);
        waitPending();
        return run_.finish();
    }

private:
    // From the watchdog's thread: the job under way hangs in the driver. A batch goes on in a fresh process
    // from the next preset (not with --list -: stdin was read already, and the restarted process would find
    // another list); otherwise, or when that fails, the run ends with every preset reported.
    void timedOut() {
        const size_t i = current_.load();
        if (i >= jobs_.size()) return;
        const std::string message =
            jobs_[i].preset.preset + ": render timed out after " + secondsText(opt_.timeout_seconds) + " s (a shader may loop forever)";
        const bool from_stdin = std::find(opt_.lists.begin(), opt_.lists.end(), "-") != opt_.lists.end();
        if (batch_ && !from_stdin && !opt_.argv.empty() && i + 1 < jobs_.size()) {
            // In a folder of our own (0700, a name nobody can plant a link at beforehand); the restarted
            // process removes it once read.
            try {
                PrivateFolder folder("batch");
                const std::string state = folder.path() + "/state.json";
                if (run_.saveState(i, jobs_[i], message, state)) {
                    folder.release();
                    restartWithState(opt_.argv, state);
                    std::error_code ec;
                    fs::remove(state, ec);  // execv failed: end here with the whole report
                    fs::remove(folder.path(), ec);
                }
            } catch (const std::exception&) {
            }
        }
        run_.finishAtTimeout(jobs_, i, message);
    }

    void waitPending() {
        if (pending_.valid()) pending_.get();
    }

    // What a sequence's frames left: the film, the PNGs written, the first error writing them.
    struct Sequence {
        std::unique_ptr<VideoPipe> video;
        std::vector<std::string> written;
        int code = kExitOk;
        std::string error;
        int frames = 0;
    };

    // One frame of a sequence: to the film and to its PNG (frame k's PNG is written while k + 1 renders).
    void sequenceFrame(const Job& job, int frame, double fps, RgbImage&& image, Sequence& seq) {
        watchdog_.arm(opt_.timeout_seconds, job.preset.preset + ": frame " + std::to_string(frame) + " timed out after " +
                                                secondsText(opt_.timeout_seconds) + " s");
        if (!opt_.video.empty()) {
            if (!seq.video) seq.video = std::make_unique<VideoPipe>(opt_.video, image.width, image.height, fps);
            seq.video->write(image.rgb);
        }
        if (opt_.out.empty()) return;
        waitPending();
        const std::string path = framePath(opt_.out, frame);
        pending_ = std::async(std::launch::async, [&seq, path, img = std::move(image)] {
            JobResult r;
            OutputRequest req;
            req.out = path;
            if (int c = writeOutputs(req, img, r); c != kExitOk && seq.code == kExitOk) {
                seq.code = c;
                seq.error = r.message;
            }
        });
        seq.written.push_back(path);
    }

    // Renders one job; its image (one preset) or its frames (a sequence) end in `last` and `seq`.
    // Throws what the preset, its assets or the environment raise.
    void render(const Job& job, RgbImage& last, Sequence& seq, JobResult& result) {
        // A sequence's budget is per frame drawn; a preset's, its load, render and write.
        watchdog_.arm(opt_.timeout_seconds, (job.preset.preset.empty() ? job_name_ : job.preset.preset) +
                                                ": render timed out after " + secondsText(opt_.timeout_seconds) +
                                                " s (a shader may loop forever)");
        // What the job read, once prepared: none of it may be an output of this job or of a later one.
        renderer_.setInputCheck([&](const std::set<std::string>& read) {
            for (const std::string& f : read) RunInputs::checkRead(f, "read by " + job.preset.preset, outputs_);
        });
        renderer_.render(job.preset.preset, frameRange(opt_, sequence_), [&](int frame, double fps, RgbImage&& image) {
            ++seq.frames;
            if (sequence_) sequenceFrame(job, frame, fps, std::move(image), seq);
            else last = std::move(image);
        });
        if (!sequence_) return;
        waitPending();
        if (seq.video) seq.video->finish();
        if (seq.code != kExitOk) throw BadInput(seq.error);
        result.output = !opt_.video.empty() ? opt_.video : seq.written.empty() ? "" : seq.written.front();
        result.message = std::to_string(seq.frames) + " frames" + (opt_.out.empty() ? "" : " to " + opt_.out) +
                         (opt_.video.empty() ? "" : " in " + opt_.video);
    }

    // The exit code of what render() threw, and the message for the report.
    int failure(const Job& job, JobResult& result) {
        try {
            throw;
        } catch (const PresetError& e) {
            result.message = e.what();
            return kExitBadInput;
        } catch (const BadInput& e) {
            result.message = e.what();
            return kExitBadInput;
        } catch (const EnvironmentError& e) {
            result.message = e.what();
        } catch (const std::bad_alloc&) {
            result.message = job.preset.preset + ": out of memory";
        } catch (const std::exception& e) {
            result.message = (job.preset.preset.empty() ? job_name_ : job.preset.preset) + ": " + e.what();
        }
        return kExitEnvironment;
    }

    void renderJob(size_t index) {
        const Job& job = jobs_[index];
        current_ = index;
        const auto start = std::chrono::steady_clock::now();
        auto seconds_since = [start] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
        JobResult result;
        result.name = job.preset.name;
        result.index = job.preset.index;
        result.preset = job.preset.preset;
        int code = kExitOk;
        RgbImage last;
        Sequence seq;  // alive until the frame being written (pending_) is handed in below
        try {
            render(job, last, seq, result);
        } catch (...) {
            code = failure(job, result);
        }
        watchdog_.disarm();
        seq.video.reset();
        if (code != kExitOk || sequence_) {
            if (code != kExitOk) {
                waitPending();
                std::cerr << result.message << "\n";
                result.status = JobStatus::Error;
            }
            result.seconds = seconds_since();
            run_.add(std::move(result), code);
            return;
        }
        // The last preset's files are written while this one rendered: hand that in first.
        waitPending();
        pending_ = std::async(std::launch::async, [this, &job, result, seconds_since, img = std::move(last)]() mutable {
            const int c = writeOutputs(job.outputs, img, result);
            if (result.status == JobStatus::Error) std::cerr << result.preset << ": " << result.message << "\n";
            result.seconds = seconds_since();
            run_.add(std::move(result), c);
        });
    }

    const HeadlessOptions& opt_;
    const std::vector<Job> jobs_;
    RunInputs inputs_;  // what the options and presets name
    const std::vector<PlannedOutput> outputs_;  // every file the run writes
    const bool batch_, sequence_;
    const std::string job_name_;
    RunReport run_;
    PresetRenderer renderer_;
    Watchdog watchdog_;
    std::atomic<size_t> current_{0};  // the job under way, for the watchdog's report
    // The PNG encoding, comparison and writing of one preset run on a worker thread while the next
    // preset renders; one is in flight at a time, so at most two images are held.
    std::future<void> pending_;
};

}  // namespace

int runHeadless(const HeadlessOptions& opt, const ResourceDirs& dirs) {
    const bool batch = isBatch(opt);
    const bool sequence = !batch && (isFramePattern(opt.out) || !opt.video.empty());
    std::vector<Job> jobs;
    RunInputs inputs;
    std::vector<PlannedOutput> outputs;
    try {
        jobs = checkedJobs(opt, batch, sequence, dirs, inputs, outputs);
    } catch (const std::exception& e) {
        std::cerr << programPrefix() << e.what() << "\n";
        return kExitBadInput;
    }
    if (!opt.save_preset.empty()) {
        if (int code = savePresetOnly(opt); code != kExitOk || (opt.out.empty() && opt.compare.empty())) return code;
    }
    std::unique_ptr<EglContext> context;
    try {
        context = std::make_unique<EglContext>();
    } catch (const EnvironmentError& e) {
        std::cerr << programPrefix() << e.what() << "\n";
        return kExitEnvironment;
    }
    // Saves killed half-way by an earlier run leave temporaries beside their targets.
    if (!batch && !opt.out.empty() && opt.out != "-")
        removeStaleTemporaries(fs::path(sequence ? framePath(opt.out, 0) : opt.out).parent_path().string());
    if (batch && !opt.out_dir.empty()) removeStaleTemporaries(opt.out_dir);

    HeadlessRun run(opt, dirs, std::move(jobs), std::move(inputs), std::move(outputs), batch, sequence);
    size_t first_job = 0;
    try {
        first_job = run.resume();
    } catch (const std::exception& e) {
        std::cerr << programPrefix() << e.what() << "\n";
        return kExitEnvironment;
    }
    return run.run(first_job);
}

}  // namespace sp
