#include "io/image_loader.h"

#include <cstdio>
#include <filesystem>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "core/bounded_read.h"
#include "core/file_names.h"
#include "io/png_reader.h"

#include <stb/stb_image.h>

namespace sp {

namespace fs = std::filesystem;

const std::set<std::string>& imageFileExtensions() {
    static const std::set<std::string> kExtensions = {".png", ".jpg", ".jpeg", ".tga", ".bmp", ".hdr"};
    return kExtensions;
}

namespace {
// stb's reason for a decode that failed ("bad huffman code", "outofmem"); never an empty message.
std::string corruptReason() {
    const char* why = stbi_failure_reason();
    return std::string("corrupt image: ") + (why && *why ? why : "the decoder gave up without saying why");
}

uint32_t be32(const std::string& s, size_t i) {
    return uint32_t(uint8_t(s[i])) << 24 | uint32_t(uint8_t(s[i + 1])) << 16 | uint32_t(uint8_t(s[i + 2])) << 8 |
           uint8_t(s[i + 3]);
}
uint32_t be16(const std::string& s, size_t i) { return uint32_t(uint8_t(s[i])) << 8 | uint8_t(s[i + 1]); }
uint32_t le16(const std::string& s, size_t i) { return uint32_t(uint8_t(s[i + 1])) << 8 | uint8_t(s[i]); }
int32_t le32(const std::string& s, size_t i) { return int32_t(le16(s, i) | le16(s, i + 2) << 16); }

[[noreturn]] void refuseSize(const std::string& path, long long w, long long h) {
    throw AssetError(path, "image is " + std::to_string(w) + "x" + std::to_string(h) + "; the limit is " +
                               std::to_string(kMaxImageDimension) + " texels a side and " +
                               std::to_string(kMaxImageTexels / (1024 * 1024)) + " Mi texels in all");
}


// A PNG's chunks must fit in the file: stb allocates what a chunk's length
// field claims before it reads the chunk (a 168-byte file claiming a 1.8 GB
// IDAT, found by fuzzing). Walks the chunk headers, linear in their number.
// Leaves the file at its start (stb reads from the current position).
std::string pngChunkProblem(FILE* f, long long file_size) {
    unsigned char head[8];
    const bool png = std::fseek(f, 0, SEEK_SET) == 0 && std::fread(head, 1, 8, f) == 8 &&
                     std::memcmp(head, "\x89PNG\r\n\x1a\n", 8) == 0;
    if (!png) {
        std::fseek(f, 0, SEEK_SET);
        return {};
    }
    long long pos = 8;
    while (pos + 12 <= file_size) {
        unsigned char chunk[8];
        if (std::fseek(f, long(pos), SEEK_SET) != 0 || std::fread(chunk, 1, 8, f) != 8) break;
        const long long length = (long long)chunk[0] << 24 | chunk[1] << 16 | chunk[2] << 8 | chunk[3];
        if (length > file_size - pos - 12) {
            std::fseek(f, 0, SEEK_SET);
            return "corrupt image: a PNG chunk claims " + std::to_string(length) + " bytes, but the file holds " +
                   std::to_string(file_size - pos - 12) + " after it";
        }
        if (std::memcmp(chunk + 4, "IEND", 4) == 0) break;
        pos += 12 + length;
    }
    std::fseek(f, 0, SEEK_SET);
    return {};
}

void decodeImage(FILE* f, size_t file_size, const std::string& path, ImageRows rows, ImageSink& sink);

// Collects the decoded rows into an Image: the texels are held once, at their 8-bit (or float) size.
class ImageBuilder : public ImageSink {
public:
    explicit ImageBuilder(Image& out) : out_(out) {}
    void begin(int width, int height, bool hdr) override {
        out_ = Image{};
        out_.width = width;
        out_.height = height;
        (hdr ? out_.hdr.resize(size_t(width) * size_t(height) * 4) : out_.rgba.resize(size_t(width) * size_t(height) * 4));
    }
    void rows(int first, int count, const void* texels) override {
        const size_t row = size_t(out_.width) * 4, at = size_t(first) * row, n = size_t(count) * row;
        if (out_.isHdr())
            std::memcpy(out_.hdr.data() + at, texels, n * sizeof(float));
        else
            std::memcpy(out_.rgba.data() + at, texels, n);
    }

private:
    Image& out_;
};

FILE* openChecked(const std::string& path, size_t& size) {
    try {
        size = checkRegularFile(path, kMaxImageFileBytes);
    } catch (const FileRefused& e) {
        throw AssetError(path, e.reason == "no such file" ? "no such image file" : e.reason);
    }
    FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throw AssetError(path, "cannot be opened for reading");
    return f;
}

}  // namespace

bool tooLarge(long long w, long long h) {
    return w > kMaxImageDimension || h > kMaxImageDimension || w * h > kMaxImageTexels;
}

bool isRadianceFile(const std::string& path) { return lowerExtension(path) == ".hdr"; }

bool headerImageSize(const std::string& s, long long& w, long long& h) {
    if (s.size() >= 24 && s.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0 && s.compare(12, 4, "IHDR") == 0) {
        w = be32(s, 16), h = be32(s, 20);
        return true;
    }
    if (s.size() >= 26 && s.compare(0, 2, "BM") == 0) {
        w = std::llabs(le32(s, 18)), h = std::llabs(le32(s, 22));
        return true;
    }
    if (s.size() >= 10 && s.compare(0, 4, "GIF8") == 0) {
        w = le16(s, 6), h = le16(s, 8);
        return true;
    }
    if (s.size() >= 22 && s.compare(0, 4, "8BPS") == 0) {
        h = be32(s, 14), w = be32(s, 18);
        return true;
    }
    if (s.size() >= 4 && uint8_t(s[0]) == 0xFF && uint8_t(s[1]) == 0xD8) {
        // JPEG: walk the marker segments to the first start-of-frame (linear, bounded by the header read).
        size_t i = 2;
        while (i + 9 < s.size()) {
            if (uint8_t(s[i]) != 0xFF) return false;
            const uint8_t marker = uint8_t(s[i + 1]);
            if (marker == 0xFF) {
                ++i;
                continue;
            }
            if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) {
                h = be16(s, i + 5), w = be16(s, i + 7);
                return true;
            }
            i += 2 + be16(s, i + 2);
        }
    }
    return false;
}

void decodeImageFile(const std::string& path, ImageSink& sink, ImageRows rows) {
    size_t size = 0;
    std::unique_ptr<FILE, int (*)(FILE*)> file(openChecked(path, size), &std::fclose);
    decodeImage(file.get(), size, path, rows, sink);
}

Image loadImageFile(const std::string& path, ImageRows rows) {
    Image img;
    ImageBuilder builder(img);
    decodeImageFile(path, builder, rows);
    return img;
}

std::optional<std::pair<long long, long long>> imageFileSize(const std::string& path) {
    try {
        checkRegularFile(path, kMaxImageFileBytes);
    } catch (const FileRefused&) {
        return std::nullopt;
    }
    std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file) return std::nullopt;
    std::string header(64 * 1024, '\0');
    header.resize(std::fread(header.data(), 1, header.size(), file.get()));
    long long w = 0, h = 0;
    if (headerImageSize(header, w, h)) return std::make_pair(w, h);
    std::fseek(file.get(), 0, SEEK_SET);
    int iw = 0, ih = 0, channels = 0;
    if (stbi_info_from_file(file.get(), &iw, &ih, &channels)) return std::make_pair((long long)iw, (long long)ih);
    return std::nullopt;
}

void decodeImageFromMemory(const std::string& bytes, const std::string& name, ImageSink& sink, ImageRows rows) {
    if (bytes.empty()) throw AssetError(name, "image has no bytes");
    if (bytes.size() > kMaxImageFileBytes) throw AssetError(name, "image is larger than the 256 MiB limit");
    // The same checks and decoder as a file's, through a FILE over the bytes.
    std::unique_ptr<FILE, int (*)(FILE*)> file(fmemopen(const_cast<char*>(bytes.data()), bytes.size(), "rb"), &std::fclose);
    if (!file) throw AssetError(name, "cannot be read");
    decodeImage(file.get(), bytes.size(), name, rows, sink);
}

namespace {
void decodeImage(FILE* f, size_t file_size, const std::string& path, ImageRows rows, ImageSink& sink) {
    // The size the header claims first: stb refuses headers of huge images without saying so
    // ("unknown image type"), and a cut file still says how big it wanted to be.
    std::string header(64 * 1024, '\0');
    header.resize(std::fread(header.data(), 1, header.size(), f));
    std::fseek(f, 0, SEEK_SET);
    long long hw = 0, hh = 0;
    if (headerImageSize(header, hw, hh) && tooLarge(hw, hh)) refuseSize(path, hw, hh);
    if (std::string problem = pngChunkProblem(f, (long long)file_size); !problem.empty()) throw AssetError(path, problem);
    if (header.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) {
        if (std::string problem = readPngRows(f, rows, sink); !problem.empty()) throw AssetError(path, problem);
        return;
    }
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_file(f, &w, &h, &channels)) {
        throw AssetError(path, std::string("not a readable image (") + stbi_failure_reason() +
                                   "); PNG, JPEG, TGA, BMP, GIF, PSD, PNM and HDR are supported");
    }
    if (w <= 0 || h <= 0) throw AssetError(path, "image has no texels");
    if (tooLarge(w, h)) refuseSize(path, w, h);
    const bool hdr = stbi_is_hdr_from_file(f);
    sink.begin(w, h, hdr);

    // stb's flip flag is global state; set it for this call only (the loader runs on one thread).
    stbi_set_flip_vertically_on_load(rows == ImageRows::BottomUp ? 1 : 0);
    int got_w = 0, got_h = 0, got_c = 0;
    std::unique_ptr<void, void (*)(void*)> data(hdr ? static_cast<void*>(stbi_loadf_from_file(f, &got_w, &got_h, &got_c, 4))
                                                    : static_cast<void*>(stbi_load_from_file(f, &got_w, &got_h, &got_c, 4)),
                                                &stbi_image_free);
    stbi_set_flip_vertically_on_load(0);
    if (!data) throw AssetError(path, corruptReason());
    if (got_w != w || got_h != h) throw AssetError(path, "corrupt image: its size changed while decoding");
    sink.rows(0, h, data.get());
}
}  // namespace

}  // namespace sp
