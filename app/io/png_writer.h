// PNG output through Debian's libstb (stb_image_write), written atomically.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sp {

// `rgb`: width*height*3 bytes, top row first. Throws std::runtime_error.
void writePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb);

}  // namespace sp
