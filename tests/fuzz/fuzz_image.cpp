// Fuzz target: the image loading path, header check then decode, as the
// texture and skybox loaders call it.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

#include "io/image_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const std::string path = [] {
        char tmpl[] = "/tmp/sp-fuzz-image-XXXXXX";
        return std::string(::mkdtemp(tmpl)) + "/image";
    }();
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    long long w = 0, h = 0;
    sp::headerImageSize(bytes, w, h);
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
    try {
        sp::loadImageFile(path, size % 2 ? sp::ImageRows::BottomUp : sp::ImageRows::TopDown);
    } catch (const sp::AssetError&) {
    }
    return 0;
}
