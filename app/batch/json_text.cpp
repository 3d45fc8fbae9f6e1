#include "batch/json_text.h"

#include <cmath>
#include <cstdio>

#include "scene/schema.h"

namespace sp::json {

std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += char(c);
        } else if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else {
            out += char(c);
        }
    }
    return out + "\"";
}

std::string number(double v) { return std::isfinite(v) ? schema::formatFloat(v) : "null"; }

std::string vec2(const glm::vec2& v) { return "[" + number(v.x) + ", " + number(v.y) + "]"; }

std::string vec3(const glm::vec3& v) { return "[" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + "]"; }

}  // namespace sp::json
