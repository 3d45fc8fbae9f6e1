#include "io/png_writer.h"

#include <csetjmp>

#include <stdexcept>

#include <png.h>
#include <zlib.h>

#include "core/atomic_file.h"

namespace sp {

namespace {
// libpng reports errors by longjmp; encodeRows keeps nothing with a destructor in its frame.
bool encodeRows(std::string* bytes, int width, int height, const uint8_t* rgb) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    if (!png) return false;
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, info ? &info : nullptr);
        return false;
    }
    png_set_write_fn(
        png, bytes,
        [](png_structp p, png_bytep data, png_size_t size) {
            static_cast<std::string*>(png_get_io_ptr(p))->append(reinterpret_cast<const char*>(data), size);
        },
        nullptr);
    // Measured on a 1280x720 frame (bench/batch_bench.sh): zlib level 1 with run-length matching and
    // the Up filter, 7 ms and 97 KB; libpng's defaults 32 ms and 70 KB; stb_image_write 58 ms, 133 KB.
    png_set_compression_level(png, 1);
    png_set_compression_strategy(png, Z_RLE);
    png_set_filter(png, 0, PNG_FILTER_UP);
    png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < height; ++y)
        png_write_row(png, const_cast<png_bytep>(rgb + size_t(y) * size_t(width) * 3));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}
}  // namespace

std::string encodePng(int width, int height, const std::vector<uint8_t>& rgb) {
    std::string bytes;
    if (width <= 0 || height <= 0 || rgb.size() != size_t(width) * size_t(height) * 3 ||
        !encodeRows(&bytes, width, height, rgb.data()))
        throw std::runtime_error("cannot encode a PNG of " + std::to_string(width) + "x" + std::to_string(height));
    return bytes;
}

void writePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb) {
    std::string bytes;
    try {
        bytes = encodePng(width, height, rgb);
    } catch (const std::runtime_error&) {
        throw std::runtime_error("cannot encode PNG for " + path);
    }
    writeFileAtomically(path, bytes);
}

}  // namespace sp
