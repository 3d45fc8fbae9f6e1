// Copying a folder someone else filled (a student's submission) into one of our own, as hostile input:
// regular files and folders only, no symbolic link followed (a link to /etc/passwd or to the teacher's
// solution is left out, named), every size capped, and nothing the copy's caller did not ask for.
//
// Hidden entries (a name starting with '.') and macOS's `__MACOSX` folders of a zip are left out. A
// file of any name is copied under the same name. The walk is at most `max_depth` folders deep (a
// recursion bounded by that, never by the tree), and every file is opened with O_NOFOLLOW relative to
// its folder's descriptor, so a link swapped in during the copy is not followed either.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace sp {

struct TreeCopyLimits {
    size_t max_entries = 1000;               // files and folders
    size_t max_file_bytes = size_t(16) << 20;
    size_t max_total_bytes = size_t(64) << 20;
    int max_depth = 8;
};

struct CopiedTree {
    std::vector<std::string> files;  // copied, relative to the root ("a/b.frag"), in the order walked
    // Left out, each "RELATIVE: why" ("wave.frag: a symbolic link (links are not followed)").
    std::vector<std::string> skipped;
    // A limit of the whole copy was hit (too many entries, too many bytes): the copy stopped there.
    std::string stopped;

    // Why `relative` was left out ("a FIFO (named pipe), not a regular file"), or "" when it was not.
    std::string whySkipped(const std::string& relative) const;
};

// Copies `from` into `to`, a folder that must not exist yet (made 0700). Throws std::runtime_error
// naming the path when `from` is not a folder or writing the copy fails.
CopiedTree copyRegularTree(const std::string& from, const std::string& to, const TreeCopyLimits& limits = {});

}  // namespace sp
