// Image files: PNG through libpng (io/png_reader.h), and through stb_image JPEG, TGA, BMP, GIF (first frame), PSD,
// PNM and Radiance HDR.
//
// Sizes are checked with stbi_info before anything is decoded, so a file
// whose header claims an absurd size is refused without allocating for it.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <utility>

#include "io/asset_error.h"
#include "texture/image.h"

namespace sp {

// The limits a texture file must satisfy. stb_image's own STBI_MAX_DIMENSIONS
// (2^24) is fixed when Debian builds libstb, so the program checks its own,
// smaller ones: no side over 16384 texels (the GL texture limit of llvmpipe
// and most GPUs), and at most 64 Mi texels (256 MiB as RGBA8).
inline constexpr int kMaxImageDimension = 16384;
inline constexpr long long kMaxImageTexels = 64ll * 1024 * 1024;
// The file itself (a regular file, core/bounded_read.h).
inline constexpr size_t kMaxImageFileBytes = size_t(256) << 20;

// Whether an image of w x h texels is over those limits (and refused for its size).
bool tooLarge(long long width, long long height);
// Whether `path` names a Radiance HDR file (by its extension): its texels are float, RGBA16F on the GPU.
bool isRadianceFile(const std::string& path);

// The size an image file's header claims (PNG, BMP, GIF, PSD, JPEG), read
// without stb: stbi_info refuses a PNG over 2^30 bytes decoded with "unknown
// image type", and the user should hear the size instead. False when the
// header is not one of these or is cut short.
bool headerImageSize(const std::string& header, long long& width, long long& height);

enum class ImageRows {
    BottomUp,  // row 0 is the bottom of the picture: 2D textures, (0,0) bottom-left
    TopDown,   // as stored in the file: cube map faces
};

// File name extensions of the formats the issue names (PNG, JPEG, TGA, BMP, HDR), lower case with the
// dot: what the Textures panel lists from assets/.
const std::set<std::string>& imageFileExtensions();

// The width and height an image file's header claims, read from its first 64 KiB without decoding
// it; nullopt when it is no image file this program reads. A comparison with a reference of another
// size costs the header only.
std::optional<std::pair<long long, long long>> imageFileSize(const std::string& path);

// Receives an image as it is decoded, so that a texture can go to the GPU strip by strip without the
// whole image ever being held twice (PNGs arrive in strips of rows, other formats in one).
class ImageSink {
public:
    virtual ~ImageSink() = default;
    // The size and kind, from the header, before anything is decoded: throwing refuses the image at
    // the cost of its header (a texture over the scene's memory budget).
    virtual void begin(int width, int height, bool hdr) = 0;
    // `count` rows from row `first` (numbered in the order asked for: ImageRows), contiguous in
    // increasing row order, each `width` RGBA texels: uint8_t, or float for HDR.
    virtual void rows(int first, int count, const void* texels) = 0;
};

// Decodes into `sink`; throws AssetError naming the file: missing, unreadable, corrupt, too large.
void decodeImageFile(const std::string& path, ImageSink& sink, ImageRows rows = ImageRows::BottomUp);
// The same for an image file's bytes in memory (a model's embedded texture); `name` names it in errors.
void decodeImageFromMemory(const std::string& bytes, const std::string& name, ImageSink& sink,
                           ImageRows rows = ImageRows::BottomUp);

// Throws AssetError naming the file: missing, unreadable, corrupt, too large.
Image loadImageFile(const std::string& path, ImageRows rows = ImageRows::BottomUp);

}  // namespace sp
