#include "headless/video_pipe.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/file_names.h"
#include "platform/gl_context.h"

namespace sp {

namespace fs = std::filesystem;

namespace {
// ffmpeg's last lines: what it said when it failed.
std::string tail(const std::string& path, size_t bytes = 600) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) return "";
    const std::streamoff size = in.tellg();
    const std::streamoff from = size > std::streamoff(bytes) ? size - std::streamoff(bytes) : 0;
    in.seekg(from);
    std::string text(size_t(size - from), '\0');
    in.read(text.data(), std::streamsize(text.size()));
    return text;
}
}  // namespace

bool isVideoPath(const std::string& path) {
    const std::string e = lowerExtension(path);
    return e == ".mp4" || e == ".mkv" || e == ".webm" || e == ".gif";
}

std::string findFfmpeg() {
    if (const char* env = std::getenv("SP_FFMPEG"); env && *env) return ::access(env, X_OK) == 0 ? env : "";
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "/usr/bin:/bin");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        if (dir.empty()) continue;
        const std::string candidate = dir + "/ffmpeg";
        if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    return "";
}

VideoPipe::VideoPipe(const std::string& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height) {
    const std::string ffmpeg = findFfmpeg();
    if (ffmpeg.empty())
        throw EnvironmentError("--video " + path + ": ffmpeg is not installed (Debian: apt install ffmpeg); "
                               "--frames N --out frame_%04d.png writes the frames as PNGs instead");
    const fs::path target(path);
    const std::string ext = lowerExtension(path);
    const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    temp_ = (dir / ("." + target.stem().string() + ".tmp-" + std::to_string(::getpid()) + ext)).string();
    log_ = temp_ + ".log";
    char size[32], rate[32];
    std::snprintf(size, sizeof size, "%dx%d", width, height);
    std::snprintf(rate, sizeof rate, "%.6g", fps);
    std::vector<std::string> args = {ffmpeg, "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo",
                                     "-pix_fmt", "rgb24", "-s", size, "-r", rate, "-i", "-"};
    if (ext == ".gif") {
        args.insert(args.end(), {"-vf", "split[a][b];[a]palettegen[p];[b][p]paletteuse"});
    } else if (ext == ".webm") {
        args.insert(args.end(), {"-c:v", "libvpx-vp9", "-pix_fmt", "yuv420p", "-b:v", "0", "-crf", "32"});
    } else {
        // yuv420p needs even sides: pad by a pixel where they are odd.
        args.insert(args.end(), {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"});
        if (ext == ".mp4") args.insert(args.end(), {"-movflags", "+faststart"});
    }
    args.push_back(temp_);

    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw EnvironmentError(std::string("--video: pipe: ") + std::strerror(errno));
    std::string why;
    ffmpeg_ = Subprocess::spawn(
        {ffmpeg, args, {ChildFd::dup(fds[0], 0), ChildFd::write("/dev/null", 1), ChildFd::write(log_, 2)}, false}, &why);
    ::close(fds[0]);
    if (!ffmpeg_) {
        ::close(fds[1]);
        throw EnvironmentError("--video: cannot start " + ffmpeg + ": " + why);
    }
    fd_ = fds[1];
}

VideoPipe::~VideoPipe() {
    if (fd_ >= 0) ::close(fd_);
    if (ffmpeg_) {
        ffmpeg_->kill(SIGTERM);
        ffmpeg_->wait();
    }
    std::error_code ec;
    if (!temp_.empty()) fs::remove(temp_, ec);
    if (!log_.empty()) fs::remove(log_, ec);
}

void VideoPipe::write(const std::vector<uint8_t>& rgb) {
    // A write to a pipe whose reader died raises SIGPIPE: ignored, so that it is an EPIPE error here.
    static const bool ignored = [] { return ::signal(SIGPIPE, SIG_IGN) != SIG_ERR; }();
    (void)ignored;
    const uint8_t* p = rgb.data();
    size_t left = size_t(width_) * size_t(height_) * 3;
    while (left > 0) {
        const ssize_t n = ::write(fd_, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw std::runtime_error("--video " + path_ + ": ffmpeg stopped reading frames: " + tail(log_));
        p += n;
        left -= size_t(n);
    }
}

void VideoPipe::finish() {
    ::close(fd_);
    fd_ = -1;
    const ExitStatus status = ffmpeg_->wait();
    ffmpeg_.reset();
    if (!status.success()) throw std::runtime_error("--video " + path_ + ": ffmpeg failed: " + tail(log_));
    std::error_code ec;
    fs::rename(temp_, path_, ec);
    if (ec) throw std::runtime_error("--video " + path_ + ": " + ec.message());
    temp_.clear();
}

}  // namespace sp
