#include "io/png_writer.h"

#include <stdexcept>

#include <stb/stb_image_write.h>

#include "core/atomic_file.h"

namespace sp {

void writePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb) {
    std::string bytes;
    auto append = [](void* ctx, void* data, int size) {
        static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), size_t(size));
    };
    if (!stbi_write_png_to_func(append, &bytes, width, height, 3, rgb.data(), width * 3))
        throw std::runtime_error("cannot encode PNG for " + path);
    writeFileAtomically(path, bytes);
}

}  // namespace sp
