// PNG output through libpng (zlib level 1: see png_writer.cpp for the figures), written atomically.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sp {

// `rgb`: width*height*3 bytes, top row first. Throws std::runtime_error.
void writePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb);
// The PNG file's bytes (for --out -, stdout).
std::string encodePng(int width, int height, const std::vector<uint8_t>& rgb);

}  // namespace sp
