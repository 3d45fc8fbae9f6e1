// JSON text for the headless outputs (--mesh-info, --probe, the reports): a string quoted
// and escaped, a number as the presets write it (null when not finite).
#pragma once

#include <string>

#include <glm/glm.hpp>

namespace sp::json {

std::string quoted(const std::string& s);
std::string number(double v);
std::string vec2(const glm::vec2& v);
std::string vec3(const glm::vec3& v);

}  // namespace sp::json
