#include "test_support.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include <gtest/gtest.h>
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

namespace sp::test {

namespace fs = std::filesystem;

namespace {
std::string quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}
std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}
}  // namespace

std::string sourceDir() { return SP_SOURCE_DIR; }
std::string playgroundBin() { return PLAYGROUND_BIN; }
std::string readText(const std::string& path) { return slurp(path); }

int countOccurrences(const std::string& text, const std::string& needle) {
    int n = 0;
    for (size_t at = 0; (at = text.find(needle, at)) != std::string::npos; at += needle.size()) ++n;
    return n;
}

RunResult runPlayground(const std::vector<std::string>& args) {
    // A generous limit: a test that expects a hang says so with its own.
    return runPlaygroundMeasured(args, 600.0);
}

MeasuredRun runPlaygroundMeasured(const std::vector<std::string>& args, double timeout_s, const std::string& cwd,
                                  const std::string& env) {
    static int counter = 0;
    std::string dir = scratchDir("runs");
    std::string base = dir + "/measured" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
    // GNU time reports the peak RSS (of the program and the children it waited for) and how it ended;
    // timeout kills a hang with SIGKILL.
    std::string cmd = (cwd.empty() ? std::string() : "cd " + quote(cwd) + " && ") + "env -u DISPLAY -u WAYLAND_DISPLAY " +
                      env + " /usr/bin/time -o " + quote(base + ".time") + " -f '%e %M %x' timeout -s KILL " +
                      std::to_string(timeout_s) + " " + quote(PLAYGROUND_BIN);
    for (const auto& a : args) cmd += " " + quote(a);
    cmd += " >" + quote(base + ".out") + " 2>" + quote(base + ".err") + " </dev/null";
    int status = std::system(cmd.c_str());
    MeasuredRun r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = slurp(base + ".out");
    r.err = slurp(base + ".err");
    // "Command terminated by signal N" or "Command exited with non-zero status N" may precede the numbers.
    std::istringstream times(slurp(base + ".time"));
    std::string line, last;
    while (std::getline(times, line)) {
        if (line.find("terminated by signal") != std::string::npos) r.signalled = true;
        if (!line.empty()) last = line;
    }
    std::istringstream nums(last);
    nums >> r.seconds >> r.peak_rss_kb;
    // timeout exits 137 when it had to kill (SIGKILL of the program); a signal of the program's own
    // shows as 128 + N from timeout too, so tell them apart by the time taken.
    if (r.exit_code == 137 && r.seconds >= timeout_s - 0.5) r.killed = true;
    else if (r.exit_code > 128) r.signalled = true;
    return r;
}

glm::vec3 Image::at(int x, int y) const {
    size_t i = (size_t(y) * size_t(width) + size_t(x)) * 3;
    return glm::vec3(rgb[i], rgb[i + 1], rgb[i + 2]) / 255.0f;
}

std::string writeImage(const std::string& dir, const std::string& name, int width, int height,
                       const std::vector<uint8_t>& rgb, const std::string& format) {
    std::string path = dir + "/" + name;
    int ok = 0;
    if (format == "png") ok = stbi_write_png(path.c_str(), width, height, 3, rgb.data(), width * 3);
    else if (format == "bmp") ok = stbi_write_bmp(path.c_str(), width, height, 3, rgb.data());
    else if (format == "tga") ok = stbi_write_tga(path.c_str(), width, height, 3, rgb.data());
    else if (format == "jpg") ok = stbi_write_jpg(path.c_str(), width, height, 3, rgb.data(), 95);
    EXPECT_TRUE(ok) << "could not write " << path;
    return path;
}

std::string writeHdrImage(const std::string& dir, const std::string& name, int width, int height,
                          const std::vector<float>& rgb) {
    std::string path = dir + "/" + name;
    EXPECT_TRUE(stbi_write_hdr(path.c_str(), width, height, 3, rgb.data())) << "could not write " << path;
    return path;
}

Image loadPng(const std::string& path) {
    Image img;
    int comp = 0;
    unsigned char* data = stbi_load(path.c_str(), &img.width, &img.height, &comp, 3);
    if (!data) return img;
    img.rgb.assign(data, data + size_t(img.width) * size_t(img.height) * 3);
    stbi_image_free(data);
    return img;
}

std::string scratchDir(const std::string& name) {
    fs::path p = fs::path(SP_TEST_OUTPUT_DIR) / name;
    fs::create_directories(p);
    return p.string();
}

std::string writeFile(const std::string& dir, const std::string& name, const std::string& text) {
    std::string path = (fs::path(dir) / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

Image render(const std::string& name, const std::string& preset_text, const std::vector<std::string>& extra) {
    std::string dir = scratchDir("render");
    std::string preset = writeFile(dir, name + ".toml", preset_text);
    std::string png = dir + "/" + name + ".png";
    std::vector<std::string> args = {"--headless", "--preset", preset, "--out", png};
    args.insert(args.end(), extra.begin(), extra.end());
    RunResult r = runPlayground(args);
    EXPECT_EQ(r.exit_code, 0) << "rendering " << name << " failed:\n" << r.err;
    return loadPng(png);
}

}  // namespace sp::test
