// A file (or a file's bytes) read in chunks of 1 MiB for the model readers (io/ply_reader.h,
// io/stl_reader.h): binary values, lines and a line's whitespace-separated tokens are read across
// chunk boundaries, and no more than two chunks are ever held.
#pragma once

#include <cstdio>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "io/model_loader.h"

namespace sp {

class ChunkedInput {
public:
    static constexpr size_t kChunk = size_t(1) << 20;

    // Reads `f`, or `bytes` when given (then `f` is null); `path` names the file in errors.
    ChunkedInput(FILE* f, const std::string* bytes, const std::string& path);
    // Hears how many bytes of the file have been read, after each chunk.
    std::function<void(size_t)> on_chunk;

    // At least `n` bytes (n <= kChunk) at data(); false when the file ends first.
    bool need(size_t n);
    const char* data() const { return p_; }
    void skip(size_t n) { p_ += n; }
    // The next line, without its "\n" or "\r\n"; false at the end of the file or for a line over
    // `max_length` bytes.
    bool line(std::string_view& out, size_t max_length);
    // The next token of the current line (at most 256 bytes, else AssetError); false at the line's end
    // or the file's.
    bool token(std::string_view& out);
    // Past the end of the current line.
    void nextLine();
    // Bytes taken so far (by line, skip and token).
    size_t consumed() const;

private:
    FILE* f_;
    const std::string* bytes_;
    std::string path_;
    std::vector<char> buffer_;
    const char* p_ = nullptr;
    const char* end_ = nullptr;
    size_t read_ = 0;
};

// Opens model file `path` (a regular file within kMaxModelFileBytes, else AssetError) and runs `read`
// over it in chunks, given its size; `progress` hears the share read, then the import phase.
LoadedModel readModelInChunks(const std::string& path, const ImportProgress& progress,
                              const std::function<LoadedModel(ChunkedInput&, size_t size)>& read);

}  // namespace sp
