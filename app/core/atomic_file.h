// Writing files so that nothing a user wrote is ever lost: the bytes go to a
// temporary file in the target's directory, are flushed, and the temporary is
// renamed over the target. A crash or a full disk leaves the old file whole.
//
// Only regular files are written: a target that is a symlink is followed to
// what it points at when that is a regular file (the link stays a link and
// the file it names gets the new bytes); a FIFO, a device, a folder, a
// dangling link or a missing parent folder is refused before anything is
// written. A run killed between creating the temporary and renaming it
// leaves `.NAME.tmp-XXXXXX`; removeStaleTemporaries() clears those later.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <string_view>

namespace sp {

// The target of `path` must be refused: what() says why, naming the path.
struct WriteRefused : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The file that writing `path` replaces: `path` itself, or the regular file a
// symlink at `path` points to. Throws WriteRefused for what may not be written.
std::string checkWritableTarget(const std::string& path);

// Writing failed for the machine's sake (a full disk, an I/O error, /dev/full as stdout): an
// environment fault (exit 1), not bad input. what() names the path and the OS error.
struct WriteFailed : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Throws WriteRefused for a target that may not be written, WriteFailed naming
// the path and the OS error when the write fails.
//
// Fault injection for tests: with SP_FAULT_KILL_DURING_SAVE=K in the
// environment the process sends itself SIGKILL during the write: after K
// bytes of the temporary (K <= size), after the flush (K = size + 1) or after
// the rename (K = size + 2).
void writeFileAtomically(const std::string& path, std::string_view bytes);

// The same written in parts, for what is too large to hold (a merged report of millions of
// entries): the temporary is made at construction, filled by write(), renamed over the target by
// commit(); destroyed without commit() (an exception on the way), it is removed and the target kept.
class AtomicFileWriter {
public:
    explicit AtomicFileWriter(const std::string& path);  // throws WriteRefused, WriteFailed
    ~AtomicFileWriter();
    AtomicFileWriter(const AtomicFileWriter&) = delete;
    AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
    void write(std::string_view bytes);  // throws WriteFailed
    void commit();                        // throws WriteFailed

private:
    std::string path_, target_, temporary_;
    int fd_ = -1;
    size_t written_ = 0;
    long long fault_ = -1;
    bool committed_ = false;
};

// The mode a file written at `target` gets: the mode of the regular file there now, else 0666 less the
// process's umask (as open(2) with O_CREAT gives).
mode_t modeForReplacement(const std::string& target);
mode_t processUmask();

// Removes our temporary files (`.NAME.tmp-XXXXXX`) in `folder` older than
// `age`, left by a run that was killed while saving. Returns how many.
int removeStaleTemporaries(const std::string& folder, std::chrono::seconds age = std::chrono::seconds(60));

// Whether a file name is one of our temporaries.
bool isTemporaryName(const std::string& filename);

}  // namespace sp
