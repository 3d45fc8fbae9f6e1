// PNG files decoded by libpng row by row, straight to 8-bit RGBA: 16-bit channels are cut to 8 bits
// as they are read (what an RGBA8 texture samples), palettes, grey and missing alpha are expanded per
// row. Nothing the size of the image is held beside the rows the caller keeps: an 8192x8192 16-bit
// PNG that stb_image decoded at 1.12 GB peak (its 16-bit image, then an 8-bit copy) costs the 256 MiB
// of its 8-bit texels, or only a strip of rows when the caller uploads them as they come.
#pragma once

#include <cstdio>
#include <string>

namespace sp {

class ImageSink;
enum class ImageRows;

// Decodes the PNG `f` (at its start) into `sink` in `order`, in strips of rows. Returns "" on success,
// else why it failed ("corrupt image: ..."): the caller names the file. Interlaced PNGs, whose rows
// are known only after the last pass, arrive as one strip.
std::string readPngRows(FILE* f, ImageRows order, ImageSink& sink);

}  // namespace sp
