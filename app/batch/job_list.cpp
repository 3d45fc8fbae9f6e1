#include "batch/job_list.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>

#include "core/bounded_read.h"
#include "io/file_listing.h"

namespace sp {

namespace fs = std::filesystem;

namespace {
constexpr size_t kMaxListBytes = size_t(64) << 20;
constexpr size_t kMaxListLines = 1000000;
constexpr size_t kMaxLineBytes = 4096;

std::string withoutToml(const std::string& path) {
    const fs::path p(path);
    return p.extension() == ".toml" ? (p.parent_path() / p.stem()).string() : path;
}
}  // namespace

std::optional<Shard> parseShard(const std::string& text) {
    const size_t slash = text.find('/');
    if (slash == std::string::npos || text.size() > 16) return std::nullopt;
    auto integer = [](const std::string& s) -> std::optional<int> {
        if (s.empty() || s.size() > 6) return std::nullopt;
        int v = 0;
        for (char c : s) {
            if (c < '0' || c > '9') return std::nullopt;
            v = v * 10 + (c - '0');
        }
        return v;
    };
    auto i = integer(text.substr(0, slash)), n = integer(text.substr(slash + 1));
    if (!i || !n || *n < 1 || *n > 100000 || *i > *n) return std::nullopt;
    return Shard{*i, *n};
}

std::vector<std::string> readPresetList(const std::string& path) {
    std::string text;
    if (path == "-") {
        char buf[65536];
        size_t n;
        while ((n = std::fread(buf, 1, sizeof buf, stdin)) > 0) {
            text.append(buf, n);
            if (text.size() > kMaxListBytes) throw BatchInputError("--list -: more than 64 MiB on stdin");
        }
    } else {
        try {
            text = readRegularFile(path, kMaxListBytes);
        } catch (const std::exception& e) {
            throw BatchInputError(std::string("--list ") + e.what());
        }
    }
    std::vector<std::string> out;
    size_t start = 0, line = 0;
    while (start < text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        ++line;
        std::string entry = text.substr(start, end - start);
        start = end + 1;
        while (!entry.empty() && (entry.back() == '\r' || entry.back() == ' ' || entry.back() == '\t')) entry.pop_back();
        size_t lead = entry.find_first_not_of(" \t");
        if (lead == std::string::npos || entry[lead] == '#') continue;
        entry = entry.substr(lead);
        if (entry.size() > kMaxLineBytes)
            throw BatchInputError("--list " + path + ":" + std::to_string(line) + ": a path longer than 4096 bytes");
        if (out.size() >= kMaxListLines) throw BatchInputError("--list " + path + ": more than 1,000,000 presets");
        out.push_back(entry);
    }
    return out;
}

std::vector<PresetJob> collectPresetJobs(const std::string& all_dir, const std::vector<std::string>& presets,
                                         const std::vector<std::string>& lists) {
    std::vector<PresetJob> jobs;
    std::set<std::string> seen;  // normalized absolute paths
    auto add = [&](const std::string& preset, const std::string& name) {
        std::error_code ec;
        const std::string key = fs::absolute(preset, ec).lexically_normal().string();
        if (!seen.insert(key).second) return;
        jobs.push_back({preset, name, withoutToml(name)});
    };
    if (!all_dir.empty()) {
        std::error_code ec;
        if (!fs::is_directory(all_dir, ec)) throw BatchInputError("--all " + all_dir + ": not a directory");
        for (const std::string& p : listFiles({all_dir}, {".toml"}, true)) {
            const std::string rel = fs::path(p).lexically_relative(fs::path(all_dir).lexically_normal()).string();
            add(p, rel.empty() || rel.rfind("..", 0) == 0 ? fs::path(p).filename().string() : rel);
        }
        if (jobs.empty()) throw BatchInputError("--all " + all_dir + ": no *.toml presets there or below");
    }
    // A preset named alone goes to the output folder by its file name.
    for (const std::string& p : presets) {
        const size_t before = jobs.size();
        add(p, p);
        if (jobs.size() > before) jobs.back().rel = fs::path(p).stem().string();
    }
    for (const std::string& list : lists)
        for (const std::string& p : readPresetList(list)) {
            const size_t before = jobs.size();
            add(p, p);
            if (jobs.size() > before) jobs.back().rel = fs::path(p).stem().string();
        }
    std::stable_sort(jobs.begin(), jobs.end(), [](const PresetJob& a, const PresetJob& b) { return a.preset < b.preset; });
    return jobs;
}

std::vector<PresetJob> shardJobs(const std::vector<PresetJob>& jobs, const Shard& shard) {
    std::vector<PresetJob> out;
    const size_t slice = size_t((shard.index + shard.count - 1) % shard.count);
    for (size_t k = 0; k < jobs.size(); ++k)
        if (k % size_t(shard.count) == slice) {
            out.push_back(jobs[k]);
            out.back().index = (long long)k;
        }
    return out;
}

}  // namespace sp
