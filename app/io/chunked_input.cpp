#include "io/chunked_input.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <memory>

#include "core/bounded_read.h"

#include "io/asset_error.h"

namespace sp {

ChunkedInput::ChunkedInput(FILE* f, const std::string* bytes, const std::string& path)
    : f_(f), bytes_(bytes), path_(path) {
    if (bytes_) {
        p_ = bytes_->data();
        end_ = p_ + bytes_->size();
    }
}

bool ChunkedInput::need(size_t n) {
    if (size_t(end_ - p_) >= n) return true;
    if (!f_) return false;
    const size_t left = size_t(end_ - p_);
    if (buffer_.empty()) buffer_.resize(2 * kChunk);
    if (left) std::memmove(buffer_.data(), p_, left);
    const size_t got = std::fread(buffer_.data() + left, 1, buffer_.size() - left, f_);
    read_ += got;
    if (on_chunk && got) on_chunk(read_);
    p_ = buffer_.data();
    end_ = p_ + left + got;
    return size_t(end_ - p_) >= n;
}

size_t ChunkedInput::consumed() const {
    return bytes_ ? size_t(p_ - bytes_->data()) : read_ - size_t(end_ - p_);
}

bool ChunkedInput::line(std::string_view& out, size_t max_length) {
    for (;;) {
        const char* nl = p_ < end_ ? static_cast<const char*>(std::memchr(p_, '\n', size_t(end_ - p_))) : nullptr;
        if (nl) {
            if (size_t(nl - p_) > max_length) return false;
            out = std::string_view(p_, size_t(nl - p_));
            if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
            p_ = nl + 1;
            return true;
        }
        const size_t have = size_t(end_ - p_);
        if (have > max_length || have >= kChunk) return false;
        if (!need(have + 1)) {
            if (have == 0) return false;
            out = std::string_view(p_, have);  // the last line, without a newline
            if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
            p_ = end_;
            return true;
        }
    }
}

bool ChunkedInput::token(std::string_view& out) {
    for (;;) {
        while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\r')) ++p_;
        if (p_ < end_) break;
        if (!need(1)) return false;
    }
    if (*p_ == '\n') return false;
    if (!need(257)) need(size_t(end_ - p_));  // the last token of the file
    const char* start = p_;
    while (p_ < end_ && !(*p_ == ' ' || *p_ == '\t' || *p_ == '\r' || *p_ == '\n')) ++p_;
    if (p_ - start > 256) throw AssetError(path_, "a value of more than 256 characters");
    out = std::string_view(start, size_t(p_ - start));
    return true;
}

void ChunkedInput::nextLine() {
    for (;;) {
        const char* nl = p_ < end_ ? static_cast<const char*>(std::memchr(p_, '\n', size_t(end_ - p_))) : nullptr;
        if (nl) {
            p_ = nl + 1;
            return;
        }
        p_ = end_;
        if (!need(1)) return;
    }
}

LoadedModel readModelInChunks(const std::string& path, const ImportProgress& progress,
                              const std::function<LoadedModel(ChunkedInput&, size_t size)>& read) {
    size_t size = 0;
    try {
        size = checkRegularFile(path, kMaxModelFileBytes);
    } catch (const FileRefused& e) {
        throw AssetError(path, e.reason == "no such file" ? "no such model file" : e.reason);
    }
    std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file) throw AssetError(path, "cannot be opened for reading");
    ChunkedInput in(file.get(), nullptr, path);
    if (progress && size > 0)
        in.on_chunk = [&](size_t got) { progress(LoadPhase::Read, float(std::min(1.0, double(got) / double(size)))); };
    LoadedModel model = read(in, size);
    if (progress) progress(LoadPhase::Import, -1.0f);
    return model;
}

}  // namespace sp
