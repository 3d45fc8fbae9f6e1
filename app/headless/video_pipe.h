// --video OUT.mp4: frames piped as raw RGB to Debian's ffmpeg, which encodes
// them (H.264 in yuv420p for .mp4 and .mkv, VP9 for .webm, a palette for .gif).
// The film goes to a temporary file beside OUT that is renamed when ffmpeg
// succeeds, so a failed run leaves no half-written film over an old one.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/subprocess.h"

namespace sp {

// The extensions --video accepts: .mp4, .mkv, .webm, .gif (lower case, with the dot).
bool isVideoPath(const std::string& path);
// The ffmpeg found on PATH (or $SP_FFMPEG); "" when there is none.
std::string findFfmpeg();

class VideoPipe {
public:
    // Starts ffmpeg; throws EnvironmentError when it is not installed or does not start.
    VideoPipe(const std::string& path, int width, int height, double fps);
    ~VideoPipe();  // an unfinished film is abandoned: ffmpeg stopped, the temporary removed
    VideoPipe(const VideoPipe&) = delete;
    VideoPipe& operator=(const VideoPipe&) = delete;

    // One frame, width x height x 3 bytes, top row first. Throws std::runtime_error when ffmpeg has gone.
    void write(const std::vector<uint8_t>& rgb);
    // Closes the pipe, waits for ffmpeg and renames the film into place; throws with ffmpeg's last
    // lines of output when it failed.
    void finish();

private:
    std::string path_, temp_, log_;
    int width_, height_;
    int fd_ = -1;
    std::optional<Subprocess> ffmpeg_;
};

}  // namespace sp
