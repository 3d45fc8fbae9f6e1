// An image on the CPU, as the loader reads it and the procedural textures
// make it, before upload. Rows run bottom to top: row 0 is v = 0, so texel
// (0,0) is the image's bottom-left, as OpenGL samples it.
#pragma once

#include <cstdint>
#include <vector>

namespace sp {

struct Image {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // 8-bit RGBA, or empty when `hdr` holds the texels
    std::vector<float> hdr;     // float RGBA of .hdr files (values may exceed 1)

    bool isHdr() const { return !hdr.empty(); }
    bool empty() const { return width <= 0 || height <= 0; }
};

}  // namespace sp
