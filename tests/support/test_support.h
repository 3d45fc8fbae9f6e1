// Helpers for tests that run the real `playground` binary and read its PNGs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace sp::test {

struct RunResult {
    int exit_code = -1;
    std::string out;  // stdout
    std::string err;  // stderr
};

// Runs build/playground with `args` (each already a single argument), with
// DISPLAY and WAYLAND_DISPLAY unset.
RunResult runPlayground(const std::vector<std::string>& args);

// A run under a hard limit, measured: what a hostile-input test checks.
struct MeasuredRun : RunResult {
    bool killed = false;        // still running at `timeout_s`: a hang
    bool signalled = false;     // ended by a signal of its own (a crash)
    double seconds = 0.0;       // wall time
    long peak_rss_kb = 0;       // the process and the children it waited for
};

// Runs build/playground with `args` in `cwd` ("" = here), killed after
// `timeout_s`, with no memory limit of its own.
MeasuredRun runPlaygroundMeasured(const std::vector<std::string>& args, double timeout_s = 60.0,
                                  const std::string& cwd = "", const std::string& env = "");

struct Image {
    int width = 0, height = 0;
    std::vector<uint8_t> rgb;  // top row first
    glm::vec3 at(int x, int y) const;  // in [0,1]
    bool empty() const { return rgb.empty(); }
};

Image loadPng(const std::string& path);

// Writes an RGB8 image (top row first) as `format`: "png", "bmp", "tga" or "jpg".
// Returns the path.
std::string writeImage(const std::string& dir, const std::string& name, int width, int height,
                       const std::vector<uint8_t>& rgb, const std::string& format = "png");
// Writes a float RGB image (top row first) as Radiance HDR.
std::string writeHdrImage(const std::string& dir, const std::string& name, int width, int height,
                          const std::vector<float>& rgb);

// A fresh folder for one test's files, under the build tree.
std::string scratchDir(const std::string& name);
std::string writeFile(const std::string& dir, const std::string& name, const std::string& text);

// Renders the preset text; fails the test (ADD_FAILURE) if it does not exit 0.
Image render(const std::string& name, const std::string& preset_text, const std::vector<std::string>& extra = {});

std::string sourceDir();      // the project's source tree
std::string playgroundBin();  // the built program
std::string readText(const std::string& path);
int countOccurrences(const std::string& text, const std::string& needle);

}  // namespace sp::test
