#include "io/file_listing.h"

#include <filesystem>

namespace sp {

namespace fs = std::filesystem;

std::vector<std::string> listFiles(const std::vector<std::string>& dirs, const std::set<std::string>& extensions,
                                   bool recursive) {
    std::set<std::string> out;
    std::error_code ec;
    for (const std::string& d : dirs) {
        if (d.empty() || !fs::is_directory(d, ec)) continue;
        auto add = [&](const fs::directory_entry& e) {
            if (e.is_regular_file() && extensions.count(e.path().extension().string()))
                out.insert(e.path().lexically_normal().string());
        };
        if (recursive)
            for (const auto& e : fs::recursive_directory_iterator(d, ec)) add(e);
        else
            for (const auto& e : fs::directory_iterator(d, ec)) add(e);
    }
    return {out.begin(), out.end()};
}

}  // namespace sp
