#include "core/file_names.h"

#include <cctype>
#include <filesystem>

namespace sp {

namespace {
bool keptAsIs(unsigned char c, bool first) {
    if (c == '_') return !first;
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
}

int hexValue(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;  // lower case is not what portableFileName writes: one spelling per name
}
}  // namespace

std::string portableFileName(std::string_view name) {
    if (name.empty()) return "_";
    static constexpr char kHex[] = "0123456789ABCDEF";
    std::string out;
    out.reserve(name.size());
    for (size_t i = 0; i < name.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(name[i]);
        if (keptAsIs(c, i == 0)) {
            out += char(c);
        } else {
            out += '%';
            out += kHex[c >> 4];
            out += kHex[c & 15];
        }
    }
    return out;
}

std::optional<std::string> decodeFileName(std::string_view file) {
    if (file == "_") return std::string();
    if (file.empty()) return std::nullopt;
    std::string out;
    for (size_t i = 0; i < file.size(); ++i) {
        const char c = file[i];
        if (c != '%') {
            if (!keptAsIs(static_cast<unsigned char>(c), i == 0)) return std::nullopt;
            out += c;
            continue;
        }
        if (i + 2 >= file.size()) return std::nullopt;
        const int hi = hexValue(file[i + 1]), lo = hexValue(file[i + 2]);
        if (hi < 0 || lo < 0) return std::nullopt;
        const unsigned char byte = static_cast<unsigned char>(hi * 16 + lo);
        if (keptAsIs(byte, i == 0)) return std::nullopt;  // written as itself, never escaped
        out += char(byte);
        i += 2;
    }
    return out;
}

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

}  // namespace sp
