#include "io/image_loader.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include <stb/stb_image.h>

namespace sp {

namespace fs = std::filesystem;

const std::set<std::string>& imageFileExtensions() {
    static const std::set<std::string> kExtensions = {".png", ".jpg", ".jpeg", ".tga", ".bmp", ".hdr"};
    return kExtensions;
}

Image loadImageFile(const std::string& path, ImageRows rows) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw AssetError(path, "no such image file");
    if (fs::is_directory(path, ec)) throw AssetError(path, "is a folder, not an image file");
    std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file) throw AssetError(path, "cannot be opened for reading");

    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_file(file.get(), &w, &h, &channels))
        throw AssetError(path, std::string("not a readable image (") + stbi_failure_reason() +
                                   "); PNG, JPEG, TGA, BMP, GIF, PSD, PNM and HDR are supported");
    if (w <= 0 || h <= 0) throw AssetError(path, "image has no texels");
    if (w > kMaxImageDimension || h > kMaxImageDimension || (long long)w * h > kMaxImageTexels)
        throw AssetError(path, "image is " + std::to_string(w) + "x" + std::to_string(h) +
                                   "; the limit is " + std::to_string(kMaxImageDimension) + " texels a side and " +
                                   std::to_string(kMaxImageTexels / (1024 * 1024)) + " Mi texels in all");

    // stb's flip flag is global state; set it for this call only (the loader runs on one thread).
    stbi_set_flip_vertically_on_load(rows == ImageRows::BottomUp ? 1 : 0);
    Image img;
    img.width = w;
    img.height = h;
    const bool hdr = stbi_is_hdr_from_file(file.get());
    int got_w = 0, got_h = 0, got_c = 0;
    if (hdr) {
        std::unique_ptr<float, void (*)(void*)> data(stbi_loadf_from_file(file.get(), &got_w, &got_h, &got_c, 4),
                                                     &stbi_image_free);
        stbi_set_flip_vertically_on_load(0);
        if (!data) throw AssetError(path, std::string("corrupt image: ") + stbi_failure_reason());
        img.hdr.assign(data.get(), data.get() + size_t(got_w) * size_t(got_h) * 4);
    } else {
        std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load_from_file(file.get(), &got_w, &got_h, &got_c, 4),
                                                       &stbi_image_free);
        stbi_set_flip_vertically_on_load(0);
        if (!data) throw AssetError(path, std::string("corrupt image: ") + stbi_failure_reason());
        img.rgba.assign(data.get(), data.get() + size_t(got_w) * size_t(got_h) * 4);
    }
    if (got_w != w || got_h != h) throw AssetError(path, "corrupt image: its size changed while decoding");
    return img;
}

}  // namespace sp
