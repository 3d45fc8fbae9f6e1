#include "io/png_reader.h"

#include <csetjmp>
#include <cstring>
#include <algorithm>
#include <vector>

#include <png.h>

#include "io/image_loader.h"

namespace sp {

namespace {

// libpng reports errors by longjmp. Every function below that calls it sets the jump point itself and
// keeps nothing with a destructor in its frame; the C++ work (the sink, the buffers) happens in the
// caller, between these calls, never across a jump.
struct PngState {
    png_structp png = nullptr;
    png_infop info = nullptr;
    char error[200] = "";
    int width = 0, height = 0;
    bool interlaced = false;
};

void onError(png_structp png, png_const_charp message) {
    auto* s = static_cast<PngState*>(png_get_error_ptr(png));
    std::snprintf(s->error, sizeof s->error, "%s", message && *message ? message : "libpng gave up without saying why");
    png_longjmp(png, 1);
}
void onWarning(png_structp, png_const_charp) {}  // ancillary trouble (a bad iCCP, a late tIME) changes no texel

// Reads the header and asks libpng for 8-bit RGBA rows whatever the file holds.
bool openPng(PngState& s, FILE* f) {
    s.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &s, &onError, &onWarning);
    if (!s.png) return false;
    s.info = png_create_info_struct(s.png);
    if (!s.info || setjmp(png_jmpbuf(s.png))) return false;
    png_init_io(s.png, f);
    // The image loader's own caps (checked again by its caller), and a cap on what an ancillary chunk
    // may inflate to: a zTXt or iCCP bomb stops at 8 MiB.
    png_set_user_limits(s.png, png_uint_32(kMaxImageDimension), png_uint_32(kMaxImageDimension));
    png_set_chunk_malloc_max(s.png, png_alloc_size_t(8) << 20);
    png_read_info(s.png, s.info);
    const int depth = png_get_bit_depth(s.png, s.info);
    const int type = png_get_color_type(s.png, s.info);
    const bool trns = png_get_valid(s.png, s.info, PNG_INFO_tRNS) != 0;
    // 16 bits to 8 by keeping the high byte, as stb_image did (and an RGBA8 texture would).
    if (depth == 16) png_set_strip_16(s.png);
    if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(s.png);
    if (type == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(s.png);
    if (trns) png_set_tRNS_to_alpha(s.png);
    if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(s.png);
    if (!(type & PNG_COLOR_MASK_ALPHA) && !trns) png_set_filler(s.png, 0xFF, PNG_FILLER_AFTER);
    s.interlaced = png_set_interlace_handling(s.png) > 1;
    png_read_update_info(s.png, s.info);
    s.width = int(png_get_image_width(s.png, s.info));
    s.height = int(png_get_image_height(s.png, s.info));
    if (png_get_rowbytes(s.png, s.info) != size_t(s.width) * 4) {
        std::snprintf(s.error, sizeof s.error, "a PNG layout this reader cannot turn into RGBA");
        return false;
    }
    return true;
}

bool readRows(PngState& s, png_bytepp rows, png_uint_32 count) {
    if (setjmp(png_jmpbuf(s.png))) return false;
    png_read_rows(s.png, rows, nullptr, count);
    return true;
}

bool readImage(PngState& s, png_bytepp rows) {
    if (setjmp(png_jmpbuf(s.png))) return false;
    png_read_image(s.png, rows);
    return true;
}

struct PngHandle {
    PngState s;
    ~PngHandle() { png_destroy_read_struct(&s.png, s.info ? &s.info : nullptr, nullptr); }
};

std::string failure(const PngState& s) { return std::string("corrupt image: ") + (*s.error ? s.error : "not a PNG"); }

}  // namespace

std::string readPngRows(FILE* f, ImageRows order, ImageSink& sink) {
    PngHandle h;
    PngState& s = h.s;
    if (!openPng(s, f)) return failure(s);
    sink.begin(s.width, s.height, false);
    const size_t row_bytes = size_t(s.width) * 4;
    const bool bottom_up = order == ImageRows::BottomUp;
    // Interlaced: the rows are complete only after the last pass, so the whole image is read at once.
    const int strip = s.interlaced ? s.height : std::max(1, std::min(s.height, int((4u << 20) / row_bytes)));
    std::vector<uint8_t> buffer(size_t(strip) * row_bytes);
    std::vector<png_bytep> pointers(static_cast<size_t>(strip));
    for (int top = 0; top < s.height; top += strip) {
        const int n = std::min(strip, s.height - top);
        // File rows top..top+n-1; bottom-up they are rows height-top-n.. and arrive reversed.
        for (int k = 0; k < n; ++k) pointers[size_t(k)] = buffer.data() + size_t(bottom_up ? n - 1 - k : k) * row_bytes;
        const bool ok = s.interlaced ? readImage(s, pointers.data()) : readRows(s, pointers.data(), png_uint_32(n));
        if (!ok) return failure(s);
        sink.rows(bottom_up ? s.height - top - n : top, n, buffer.data());
    }
    return {};
}

}  // namespace sp
