// Live-reload latency (issue #4): from the rename() of a saved shader to the
// first frame presented with the new program, over 100 saves, split into
//   detection  rename -> the watcher's reader thread sees the event
//   settle     event -> the frame loop takes the settled change (quiet period + frame)
//   build      taken -> program rebuilt and the scene reconciled (GLSL compile and link, and the
//              program sent to the watchdog's trial on its worker thread)
//   present    built -> the frame drawn with it is swapped (includes Mesa's LLVM code generation,
//              which happens at the first draw, beside the trial, and the wait for its verdict)
// Run under an X server (bench/reload_bench.sh starts Xvfb):
//   reload_latency PLAYGROUND WORK_DIR [SAVES]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <regex>
#include <signal.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

static long long nowNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
}

static std::string slurp(const std::string& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

static void put(const std::string& p, const std::string& text) { std::ofstream(p) << text; }

// Each save is new code: a constant no earlier run used, so Mesa's shader
// cache cannot answer for the compiler.
static std::string fragment(int i) {
    static const long long run = std::chrono::system_clock::now().time_since_epoch().count();
    char buf[300];
    std::snprintf(buf, sizeof buf,
                  "#version 330 core\nlayout(location = 0) out vec4 FragColor;\n"
                  "void main() { FragColor = vec4(%.4f, 0.5, 0.25, 1.0) + vec4(%lld.0 * 1e-30); }\n",
                  (i % 100) / 100.0, (run % 1000000) * 1000 + i);
    return buf;
}

struct Stat {
    std::vector<double> ms;
    double pct(double p) {
        std::sort(ms.begin(), ms.end());
        return ms.empty() ? 0.0 : ms[std::min(ms.size() - 1, size_t(p * double(ms.size() - 1) + 0.5))];
    }
};

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: reload_latency PLAYGROUND WORK_DIR [SAVES]\n");
        return 2;
    }
    const std::string bin = argv[1], dir = argv[2];
    const int saves = argc > 3 ? std::atoi(argv[3]) : 100;
    fs::remove_all(dir);
    fs::create_directories(dir);
    put(dir + "/solid.vert",
        "#version 330 core\nlayout(location = 0) in vec3 position;\nuniform mat4 model, view, projection;\n"
        "void main() { gl_Position = projection * view * model * vec4(position, 1.0); }\n");
    put(dir + "/solid.frag", fragment(0));
    put(dir + "/bench.toml",
        "[mesh]\nsource = \"sphere\"\nresolution = 256\n[shading]\nmodel = \"custom\"\n"
        "vertex = \"solid.vert\"\nfragment = \"solid.frag\"\n");
    const std::string log = dir + "/playground.log";
    pid_t pid = fork();
    if (pid == 0) {
        int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(fd, 2);
        dup2(fd, 1);
        execl(bin.c_str(), bin.c_str(), "--preset", (dir + "/bench.toml").c_str(), "--hide-ui", "--no-vsync",
              "--log-reload-timing", (char*)nullptr);
        _exit(127);
    }
    std::this_thread::sleep_for(std::chrono::seconds(3));  // window up, first frames drawn

    static const std::regex line_re(
        R"(reload-timing: event_ns=(-?\d+) taken_ns=(-?\d+) built_ns=(-?\d+) presented_ns=(-?\d+))");
    Stat detection, settle, build, present, total;
    size_t seen = 0;
    int missed = 0;
    for (int i = 1; i <= saves; ++i) {
        put(dir + "/solid.frag.new", fragment(i));
        const long long renamed = nowNs();
        fs::rename(dir + "/solid.frag.new", dir + "/solid.frag");
        bool got = false;
        for (int wait = 0; wait < 400 && !got; ++wait) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            std::string text = slurp(log);
            std::vector<std::smatch> found;
            auto begin = std::sregex_iterator(text.begin(), text.end(), line_re);
            size_t count = size_t(std::distance(begin, std::sregex_iterator()));
            if (count <= seen) continue;
            std::smatch m;
            auto it = std::sregex_iterator(text.begin(), text.end(), line_re);
            for (size_t k = 0; k + 1 < count; ++k) ++it;
            m = *it;
            seen = count;
            long long ev = std::stoll(m[1]), tk = std::stoll(m[2]), bu = std::stoll(m[3]), pr = std::stoll(m[4]);
            detection.ms.push_back((ev - renamed) / 1e6);
            settle.ms.push_back((tk - ev) / 1e6);
            build.ms.push_back((bu - tk) / 1e6);
            present.ms.push_back((pr - bu) / 1e6);
            total.ms.push_back((pr - renamed) / 1e6);
            got = true;
        }
        if (!got) ++missed;
        std::this_thread::sleep_for(std::chrono::milliseconds(60));
    }
    kill(pid, SIGTERM);
    waitpid(pid, nullptr, 0);
    std::printf("saves: %d, reloads measured: %zu, missed: %d\n", saves, total.ms.size(), missed);
    std::printf("%-10s %9s %9s\n", "phase", "median", "p95");
    auto row = [](const char* name, Stat& s) { std::printf("%-10s %7.2f ms %7.2f ms\n", name, s.pct(0.5), s.pct(0.95)); };
    row("detection", detection);
    row("settle", settle);
    row("build", build);
    row("present", present);
    row("total", total);

    // One frame of the same scene, drawn continuously (no reload): what "one frame" is in the goal.
    const std::string frames_log = dir + "/frames.log";
    std::string cmd = "'" + bin + "' --preset '" + dir + "/bench.toml' --hide-ui --no-vsync --log-frame-times --frames 300 > '" +
                      frames_log + "' 2>&1";
    double frame_ms = -1;
    if (std::system(cmd.c_str()) == 0) {
        std::smatch m;
        std::string text = slurp(frames_log);
        if (std::regex_search(text, m, std::regex(R"(frame-time-median-ms: ([0-9.]+))"))) frame_ms = std::stod(m[1]);
    }
    if (frame_ms > 0) {
        // present = Mesa's code generation at the first draw + that frame.
        const double compile = build.pct(0.5) + (present.pct(0.5) - frame_ms);
        std::printf("one frame (steady, same scene): %.2f ms\n", frame_ms);
        std::printf("compile (build + code generation = present - one frame): %.2f ms\n", compile);
        std::printf("one frame + compile: %.2f ms; one 60 Hz display frame + compile: %.2f ms; whole (median): %.2f ms\n",
                    frame_ms + compile, 1000.0 / 60.0 + compile, total.pct(0.5));
    }
    return missed == 0 ? 0 : 1;
}
