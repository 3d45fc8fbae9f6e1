// A folder of our own for temporary and state files: made by mkdtemp (mode 0700, a name nobody can
// guess or plant beforehand) under $XDG_RUNTIME_DIR when it is set and usable, else $TMPDIR or /tmp,
// and removed with everything in it when its owner goes.
#pragma once

#include <string>

namespace sp {

class PrivateFolder {
public:
    // `purpose` goes into the name ("shader-playground-grade-XXXXXX"). Throws std::runtime_error.
    explicit PrivateFolder(const std::string& purpose);
    ~PrivateFolder();
    PrivateFolder(const PrivateFolder&) = delete;
    PrivateFolder& operator=(const PrivateFolder&) = delete;

    const std::string& path() const { return path_; }
    // Keeps the folder when this goes (a state handed to the next process, which removes it).
    std::string release() {
        keep_ = true;
        return path_;
    }

private:
    std::string path_;
    bool keep_ = false;
};

}  // namespace sp
