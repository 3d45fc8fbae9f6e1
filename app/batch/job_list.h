// Which presets a headless batch renders and where each one's files go:
// --all DIR (recursively, keeping the relative path), several --preset, and
// --list FILE (one path a line, "-" for stdin), then --shard I/N's slice.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sp {

struct BatchInputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct PresetJob {
    std::string preset;  // the file to load
    std::string name;    // its path relative to --all's folder ("sub/x.toml"); the given path otherwise
    std::string rel;     // where its outputs go below an output folder, without extension ("sub/x")
    long long index = -1;  // its place in the whole batch, before --shard took a slice (reports merge by it)
};

struct Shard {
    int index = 1, count = 1;  // 1-based; 0/N names the same slice as N/N (a Slurm array counted from 0)
};

// "I/N" with 0 <= I <= N and 1 <= N <= 100000; nullopt when it is not that.
std::optional<Shard> parseShard(const std::string& text);

// The presets of the sources, without duplicates, sorted by path. Throws
// BatchInputError for a folder that is not one, an unreadable or oversized list.
// `stdin_text` is read for a list named "-" (read by the caller, with its cap).
std::vector<PresetJob> collectPresetJobs(const std::string& all_dir, const std::vector<std::string>& presets,
                                         const std::vector<std::string>& lists);

// The jobs of slice I of N: the sorted list's entries k with k mod N = I - 1 (round robin, so slow
// presets that sort together spread over the shards).
std::vector<PresetJob> shardJobs(const std::vector<PresetJob>& jobs, const Shard& shard);

// The paths of a --list file: one a line; blank lines and lines starting with '#' skipped; at most
// 1,000,000 lines of 4096 bytes in 64 MiB. "-" reads stdin. Throws BatchInputError.
std::vector<std::string> readPresetList(const std::string& path);

}  // namespace sp
