// A missing, unreadable or corrupt asset (model, image), named by its file.
#pragma once

#include <stdexcept>
#include <string>

namespace sp {

struct AssetError : std::runtime_error {
    std::string file;
    explicit AssetError(const std::string& file_, const std::string& message)
        : std::runtime_error(file_ + ": " + message), file(file_) {}
};

}  // namespace sp
