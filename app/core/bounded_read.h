// Reading files a user names, as hostile input: only regular files (after
// following symlinks), never more than a cap. A FIFO, a device such as
// /dev/zero or /dev/urandom, a folder or an oversized file is refused with a
// reason before anything is allocated for it; a file that grows while it is
// read is refused at the cap, never read to the end.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace sp {

constexpr size_t kMiB = size_t(1) << 20;
// Presets and shaders (a shader's includes count against its cap).
constexpr size_t kMaxTextFileBytes = 1 * kMiB;
// Model files handed to assimp.
constexpr size_t kMaxModelFileBytes = 512 * kMiB;

// A file that is not there, not a regular file, too big or unreadable.
// what(): "PATH: REASON".
struct FileRefused : std::runtime_error {
    std::string path;
    std::string reason;
    FileRefused(std::string path_, std::string reason_)
        : std::runtime_error(path_ + ": " + reason_), path(std::move(path_)), reason(std::move(reason_)) {}
};

// "1 MiB", "512 MiB", "300 bytes": sizes in messages.
std::string formatBytes(size_t bytes);

// The size of `path` if it names (after symlinks) a regular file of at most
// `cap` bytes; throws FileRefused otherwise.
size_t checkRegularFile(const std::string& path, size_t cap);

// The whole of `path`, checked as above; a file that grows past `cap` while
// being read is refused too. Throws FileRefused.
std::string readRegularFile(const std::string& path, size_t cap);

}  // namespace sp
