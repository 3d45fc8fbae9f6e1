// Texture sampling as the GL specification defines it, on the CPU, for tests
// that compare rendered texels with the wrap modes, filters and parallax
// formulas. Images here are RGB8, top row first (as files store them), and
// texture coordinates put (0,0) at the image's bottom-left.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace sp::test {

enum class Wrap { Repeat, Mirrored, ClampEdge, ClampBorder };

// GL 4.6 section 8.14.2: the wrapped coordinate in [0,1], or -1 for "border".
inline float wrapCoordinate(float s, Wrap w) {
    switch (w) {
        case Wrap::Repeat: return s - std::floor(s);
        case Wrap::Mirrored: {
            float m = std::fmod(s, 2.0f);
            if (m < 0.0f) m += 2.0f;
            return m > 1.0f ? 2.0f - m : m;
        }
        case Wrap::ClampEdge: return std::clamp(s, 0.0f, 1.0f);
        case Wrap::ClampBorder: return (s < 0.0f || s > 1.0f) ? -1.0f : s;
    }
    return s;
}

struct RefTexture {
    int width = 0, height = 0;
    std::vector<glm::vec3> texels;  // bottom row first: texel (i, j) at j * width + i

    glm::vec3 texel(int i, int j) const { return texels[size_t(j) * size_t(width) + size_t(i)]; }

    // GL_NEAREST at (u, v): the texel whose square holds the wrapped coordinate.
    // `border` when either coordinate falls outside under ClampBorder.
    glm::vec3 nearest(glm::vec2 uv, Wrap ws, Wrap wt, glm::vec3 border = glm::vec3(0.0f)) const {
        float s = wrapCoordinate(uv.x, ws), t = wrapCoordinate(uv.y, wt);
        if (s < 0.0f || t < 0.0f) return border;
        int i = std::min(int(std::floor(s * float(width))), width - 1);
        int j = std::min(int(std::floor(t * float(height))), height - 1);
        return texel(i, j);
    }

    // How far (in texels) a coordinate lies from the nearest texel edge after wrapping:
    // pixels too close to an edge are not compared (8-bit rasterization is not exact there).
    float edgeDistance(glm::vec2 uv, Wrap ws, Wrap wt) const {
        auto d = [](float c, int n) {
            float x = c * float(n);
            float f = x - std::floor(x);
            return std::min(f, 1.0f - f);
        };
        float s = wrapCoordinate(uv.x, ws), t = wrapCoordinate(uv.y, wt);
        if (s < 0.0f || t < 0.0f) return 1.0f;
        // Near 0 or 1 under clamping the coordinate is inside the edge texel: far from a seam that matters.
        float ds = (ws == Wrap::ClampEdge && (uv.x <= 0.0f || uv.x >= 1.0f)) ? 1.0f : d(s, width);
        float dt = (wt == Wrap::ClampEdge && (uv.y <= 0.0f || uv.y >= 1.0f)) ? 1.0f : d(t, height);
        // A coordinate outside [0,1] under clamp to border sits far from texels; at exactly 0/1 it is an edge.
        return std::min(ds, dt);
    }
};

}  // namespace sp::test
