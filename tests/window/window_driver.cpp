#include "window_driver.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <algorithm>
#include <fstream>
#include <vector>
#include <sys/wait.h>
#include <thread>

#include <gtest/gtest.h>
#include <unistd.h>

namespace sp::test {

namespace {
std::string capture(const std::string& cmd) {
    std::string out;
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return out;
    char buf[256];
    while (fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
    return out;
}
}  // namespace

void settle(double seconds) { std::this_thread::sleep_for(std::chrono::duration<double>(seconds)); }

PlaygroundWindow::PlaygroundWindow(const std::vector<std::string>& args, const std::string& config_dir) {
    releaseKeys();
    static int counter = 0;
    const std::string run = "run" + std::to_string(getpid()) + "_" + std::to_string(counter++);
    log_ = scratchDir("window_logs") + "/" + run + ".log";
    std::string config = config_dir;
    if (config.empty()) {
        config = scratchDir("window_config") + "/" + run;
        std::system(("rm -rf '" + config + "'").c_str());
    }
    pid_ = fork();
    if (pid_ == 0) {
        setenv("XDG_CONFIG_HOME", config.c_str(), 1);
        int fd = open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(fd, 1);
        dup2(fd, 2);
        std::vector<std::string> all = {playgroundBin()};
        all.insert(all.end(), args.begin(), args.end());
        std::vector<char*> argv;
        for (auto& a : all) argv.push_back(a.data());
        argv.push_back(nullptr);
        execv(argv[0], argv.data());
        _exit(127);
    }
    // The window's id, once it is mapped (xdotool --sync would wait forever on a crash).
    for (int i = 0; i < 200 && !window_id_; ++i) {
        int status;
        if (waitpid(pid_, &status, WNOHANG) == pid_) {
            exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
            pid_ = -1;
            return;
        }
        std::string id = capture("timeout 5 xdotool search --onlyvisible --pid " + std::to_string(pid_) + " 2>/dev/null");
        if (!id.empty()) window_id_ = std::stoul(id);
        else settle(0.1);
    }
    settle(0.5);  // the first frames
}

long PlaygroundWindow::residentKiB() const {
    if (pid_ <= 0) return -1;
    std::ifstream in("/proc/" + std::to_string(pid_) + "/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
    return -1;
}

void PlaygroundWindow::releaseKeys() {
    std::system("timeout 10 xdotool keyup Escape keyup ctrl keyup shift 2>/dev/null");
}

PlaygroundWindow::~PlaygroundWindow() {
    if (pid_ > 0) {
        kill(pid_, SIGKILL);
        waitpid(pid_, nullptr, 0);
    }
}

void PlaygroundWindow::key(const std::string& keysym) {
    std::system(("timeout 10 xdotool key --window " + std::to_string(window_id_) + " " + keysym).c_str());
}

void PlaygroundWindow::type(const std::string& text) {
    const std::string file = scratchDir("window_typing") + "/typed_" + std::to_string(window_id_) + ".txt";
    size_t at = 0;
    while (at <= text.size()) {
        const size_t end = std::min(text.find('\n', at), text.size());
        if (end > at) {
            std::ofstream(file, std::ios::binary | std::ios::trunc) << text.substr(at, end - at);
            std::system(("timeout 60 xdotool type --delay 8 --window " + std::to_string(window_id_) + " --file '" + file + "'")
                            .c_str());
        }
        if (end == text.size()) break;
        hold("Return");
        at = end + 1;
    }
}

void PlaygroundWindow::hold(const std::string& chord) {
    std::string down, up;
    size_t at = 0;
    std::vector<std::string> keys;
    while (at <= chord.size()) {
        const size_t plus = std::min(chord.find('+', at), chord.size());
        keys.push_back(chord.substr(at, plus - at));
        at = plus + 1;
    }
    for (const std::string& k : keys) down += " keydown " + k;
    for (auto it = keys.rbegin(); it != keys.rend(); ++it) up += " keyup " + *it;
    std::system(("timeout 10 xdotool" + down + " sleep 0.12" + up).c_str());
}

void PlaygroundWindow::click(int x, int y) {
    std::string w = std::to_string(window_id_);
    std::system(("timeout 10 xdotool mousemove --window " + w + " " + std::to_string(x) + " " + std::to_string(y) +
                 " sleep 0.2 click 1 sleep 0.2 mousemove --window " + w + " 640 700")
                    .c_str());
}

void PlaygroundWindow::drag(int x, int y, int dx, int dy, int button) {
    std::string w = std::to_string(window_id_), b = std::to_string(button);
    std::string cmd = "timeout 20 xdotool mousemove --window " + w + " " + std::to_string(x) + " " + std::to_string(y) +
                      " sleep 0.2 mousedown " + b;
    // In steps, as a hand moves: the program sees several frames of motion.
    for (int i = 1; i <= 10; ++i)
        cmd += " sleep 0.03 mousemove --window " + w + " " + std::to_string(x + dx * i / 10) + " " +
               std::to_string(y + dy * i / 10);
    cmd += " sleep 0.2 mouseup " + b;
    std::system(cmd.c_str());
}

void PlaygroundWindow::resize(int width, int height) {
    std::system(("timeout 10 xdotool windowsize --sync " + std::to_string(window_id_) + " " + std::to_string(width) + " " +
                 std::to_string(height))
                    .c_str());
}

Image PlaygroundWindow::photograph() {
    if (pid_ > 0) {
        int status;
        if (waitpid(pid_, &status, WNOHANG) == pid_) {
            exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
            ADD_FAILURE() << "playground exited early with status " << exit_code_ << ":\n" << readLog();
            pid_ = -1;
        }
    }
    static int counter = 0;
    std::string png = scratchDir("window_photos") + "/" + ::testing::UnitTest::GetInstance()->current_test_info()->name() +
                      "_" + std::to_string(counter++) + ".png";
    std::system(("timeout 20 import -window " + std::to_string(window_id_) + " " + png).c_str());
    return loadPng(png);
}

bool PlaygroundWindow::running() {
    if (pid_ <= 0) return false;
    int status;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        pid_ = -1;
        return false;
    }
    return true;
}

int PlaygroundWindow::close(double timeout_s, const std::string& answer) {
    if (pid_ <= 0) return exit_code_;
    key("Escape");
    // The window is gone before xdotool sends the release, and xdotool gives
    // up: the X server would keep Escape pressed and close the next window.
    releaseKeys();
    bool answered = answer.empty();
    auto start = std::chrono::steady_clock::now();
    while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < timeout_s) {
        if (!answered && readLog().find("unsaved changes to ") != std::string::npos) {
            key(answer);
            releaseKeys();
            answered = true;
        }
        int status;
        if (waitpid(pid_, &status, WNOHANG) == pid_) {
            pid_ = -1;
            return exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        }
        settle(0.05);
    }
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
    return -1;
}

std::string PlaygroundWindow::readLog() const { return readText(log_); }

}  // namespace sp::test
