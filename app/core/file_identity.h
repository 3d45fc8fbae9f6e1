// Whether two paths are one file, however they are spelt: through `..` and `./`, through symbolic
// links (of the file or of a folder on the way), and as hard links (the same device and inode). For the
// rule that a run never writes over a file it reads.
#pragma once

#include <sys/types.h>

#include <string>

namespace sp {

struct FileIdentity {
    std::string canonical;  // the absolute path with `.`, `..` and every existing link resolved
    bool exists = false;
    dev_t device = 0;
    ino_t inode = 0;
    bool folder = false;
};

FileIdentity identify(const std::string& path);
// The same file: one inode, or (for what does not exist yet) one canonical path.
bool sameFile(const FileIdentity& a, const FileIdentity& b);
// `file` is `folder` or lies somewhere under it.
bool within(const FileIdentity& file, const FileIdentity& folder);

}  // namespace sp
