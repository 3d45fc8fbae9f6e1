#include "geometry/cube_map.h"

#include <algorithm>
#include <cmath>

namespace sp {

glm::vec3 skyDirection(const glm::mat4& view, const glm::mat4& projection, glm::vec2 ndc) {
    const glm::mat4 rotation = glm::mat4(glm::mat3(view));
    const glm::vec4 far_point = glm::inverse(projection * rotation) * glm::vec4(ndc, 1.0f, 1.0f);
    return glm::normalize(glm::vec3(far_point) / far_point.w);
}

CubeMapTexel cubeMapTexel(glm::vec3 d, int size) {
    const glm::vec3 a = glm::abs(d);
    CubeMapTexel c;
    float sc = 0.0f, tc = 0.0f, ma = 1.0f;
    if (a.x >= a.y && a.x >= a.z) {
        c.face = d.x >= 0.0f ? 0 : 1;
        sc = d.x >= 0.0f ? -d.z : d.z;
        tc = -d.y;
        ma = a.x;
    } else if (a.y >= a.z) {
        c.face = d.y >= 0.0f ? 2 : 3;
        sc = d.x;
        tc = d.y >= 0.0f ? d.z : -d.z;
        ma = a.y;
    } else {
        c.face = d.z >= 0.0f ? 4 : 5;
        sc = d.z >= 0.0f ? d.x : -d.x;
        tc = -d.y;
        ma = a.z;
    }
    if (!(ma > 0.0f)) return c;  // no direction: the face centre of +X
    c.st = glm::vec2((sc / ma + 1.0f) * 0.5f, (tc / ma + 1.0f) * 0.5f);
    const int last = std::max(size, 1) - 1;
    c.texel = glm::ivec2(std::clamp(int(std::floor(c.st.x * float(size))), 0, last),
                         std::clamp(int(std::floor(c.st.y * float(size))), 0, last));
    return c;
}

const char* cubeFaceName(int face) {
    static const char* const kNames[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
    return face >= 0 && face < 6 ? kNames[face] : "?";
}

}  // namespace sp
