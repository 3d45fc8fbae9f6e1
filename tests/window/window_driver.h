// Drives the real playground window under Xvfb: start it, find it, send keys
// and clicks with xdotool, photograph it with ImageMagick's import.
#pragma once

#include <string>
#include <vector>

#include "test_support.h"

namespace sp::test {

class PlaygroundWindow {
public:
    // Starts `playground ARGS` with the current DISPLAY and waits for its window. Each window gets a
    // fresh config folder (XDG_CONFIG_HOME: imgui.ini, window.toml) unless `config_dir` names one.
    explicit PlaygroundWindow(const std::vector<std::string>& args, const std::string& config_dir = "");
    ~PlaygroundWindow();

    bool ok() const { return window_id_ != 0; }
    long residentKiB() const;  // VmRSS of the playground process, -1 if gone
    void key(const std::string& keysym);  // xdotool key names: "1", "Escape", "ctrl+s"
    // Typed as keys (xdotool type), each newline a Return held for a frame: Dear ImGui 1.86 reads key
    // state once a frame, so a press and release between two frames is lost (characters are queued).
    void type(const std::string& text);
    // A chord held for a frame, for the same reason: "ctrl+a", "ctrl+s".
    void hold(const std::string& chord);
    void click(int x, int y);             // window coordinates
    void drag(int x, int y, int dx, int dy, int button = 1);  // press at (x,y), move by (dx,dy), release
    void resize(int width, int height);
    Image photograph();                   // import -window ID
    // Sends Escape and waits for the exit code (-1 when it had to be killed). When the window asks about
    // unsaved changes, `answer` is the key it gets ("d" discards, "s" saves, "" leaves the prompt open).
    int close(double timeout_s = 20.0, const std::string& answer = "d");
    // Whether the process still runs.
    bool running();
    const std::string& log() const { return log_; }
    std::string readLog() const;

private:
    static void releaseKeys();  // keys left pressed in the X server by an earlier xdotool
    int pid_ = -1;
    unsigned long window_id_ = 0;
    std::string log_;
    int exit_code_ = -1;
};

// Lets the program draw a few frames after input.
void settle(double seconds = 0.7);

}  // namespace sp::test
