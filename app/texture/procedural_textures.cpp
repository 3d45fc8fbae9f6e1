#include "texture/procedural_textures.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace sp {

namespace {

using Rgb = glm::vec3;

uint8_t toByte(float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

Image blank(int w, int h) {
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.assign(size_t(w) * size_t(h) * 4, 255);
    return img;
}

void put(Image& img, int x, int y, const Rgb& c) {
    uint8_t* p = &img.rgba[(size_t(y) * size_t(img.width) + size_t(x)) * 4];
    p[0] = toByte(c.r);
    p[1] = toByte(c.g);
    p[2] = toByte(c.b);
    p[3] = 255;
}

// A small integer hash (for per-brick variation and noise lattices): same input, same output.
uint32_t hash(uint32_t x, uint32_t y, uint32_t seed) {
    uint32_t h = x * 374761393u + y * 668265263u + seed * 2246822519u;
    h = (h ^ (h >> 13)) * 1274126177u;
    return h ^ (h >> 16);
}
float hash01(uint32_t x, uint32_t y, uint32_t seed) { return float(hash(x, y, seed) & 0xffffff) / float(0xffffff); }

Rgb hsv(float h, float s, float v) {
    h = (h - std::floor(h)) * 6.0f;
    int i = int(h) % 6;
    float f = h - std::floor(h);
    float p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    switch (i) {
        case 0: return {v, t, p};
        case 1: return {q, v, p};
        case 2: return {p, v, t};
        case 3: return {p, q, v};
        case 4: return {t, p, v};
        default: return {v, p, q};
    }
}

Image checker(int size, int cells, const Rgb& a, const Rgb& b) {
    Image img = blank(size, size);
    const int cell = size / cells;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) put(img, x, y, ((x / cell + y / cell) % 2 == 0) ? a : b);
    return img;
}

// 3x5 glyphs, top row first, for the uv_grid labels.
const char* glyph(char c) {
    switch (c) {
        case 'A': return ".#.#.#####.##.#";
        case 'B': return "##.#.###.#.###.";
        case 'C': return ".###..#..#...##";
        case 'D': return "##.#.##.##.###.";
        case 'E': return "####..##.#..###";
        case 'F': return "####..##.#..#..";
        case 'G': return ".###..#.##.#.##";
        case 'H': return "#.##.#####.##.#";
        case '1': return ".#.##..#..#.###";
        case '2': return "##...#.#.#..###";
        case '3': return "##...#.#...###.";
        case '4': return "#.##.####..#..#";
        case '5': return "####..##...###.";
        case '6': return ".###..####.####";
        case '7': return "###..#.#..#..#.";
        case '8': return "####.#####.####";
        default: return "...............";
    }
}

// Draws `text` with its top-left at (x0, y_top) in image rows counted from the top.
void drawText(Image& img, int x0, int y_top, int scale, const std::string& text, const Rgb& color) {
    for (size_t k = 0; k < text.size(); ++k) {
        const char* g = glyph(text[k]);
        for (int gy = 0; gy < 5; ++gy)
            for (int gx = 0; gx < 3; ++gx) {
                if (g[gy * 3 + gx] != '#') continue;  // every glyph is 15 characters
                for (int sy = 0; sy < scale; ++sy)
                    for (int sx = 0; sx < scale; ++sx) {
                        int x = x0 + int(k) * 4 * scale + gx * scale + sx;
                        int y_from_top = y_top + gy * scale + sy;
                        int y = img.height - 1 - y_from_top;  // rows run bottom to top
                        if (x >= 0 && x < img.width && y >= 0 && y < img.height) put(img, x, y, color);
                    }
            }
    }
}

Image uvGrid() {
    const int size = 512, cells = 8, cell = size / cells;
    Image img = blank(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            int cx = x / cell, cy = y / cell;
            // A hue per column, lighter and darker rows alternating, a dark line on cell edges.
            Rgb c = hsv(float(cx) / cells, 0.55f, (cx + cy) % 2 == 0 ? 0.95f : 0.75f);
            if (x % cell == 0 || y % cell == 0) c = Rgb(0.15f);
            put(img, x, y, c);
        }
    for (int cy = 0; cy < cells; ++cy)
        for (int cx = 0; cx < cells; ++cx) {
            std::string label{char('A' + cx), char('1' + cy)};
            const int scale = 5;  // glyphs 15x25 texels
            int x0 = cx * cell + (cell - (4 * 2 - 1) * scale) / 2;
            int top = (cells - 1 - cy) * cell + (cell - 5 * scale) / 2;
            drawText(img, x0, top, scale, label, Rgb(0.05f));
        }
    return img;
}

// Bricks 128x64 texels in a 512^2 tile, alternate rows offset by half a brick,
// mortar 8 texels wide. Height: 1 on a brick's face, falling to 0 over a 6-texel bevel, 0 in the mortar.
constexpr int kBrickSize = 512, kBrickW = 128, kBrickH = 64, kMortar = 8, kBevel = 6;

struct BrickTexel {
    float height;
    int brick_x, brick_y;  // which brick (for colour variation)
    bool mortar;
};

BrickTexel brickAt(int x, int y) {
    x = ((x % kBrickSize) + kBrickSize) % kBrickSize;
    y = ((y % kBrickSize) + kBrickSize) % kBrickSize;
    int row = y / kBrickH;
    int xs = (x + (row % 2) * (kBrickW / 2)) % kBrickSize;
    int bx = xs / kBrickW;
    int lx = xs % kBrickW, ly = y % kBrickH;
    // Distance inside the brick's face from the mortar (half the mortar on each side).
    int half = kMortar / 2;
    int dx = std::min(lx - half, kBrickW - 1 - half - lx);
    int dy = std::min(ly - half, kBrickH - 1 - half - ly);
    int d = std::min(dx, dy);
    BrickTexel t{0.0f, bx, row, d < 0};
    if (d >= 0) t.height = std::min(1.0f, float(d + 1) / float(kBevel));
    return t;
}

Image bricks(TextureRole role) {
    Image img = blank(kBrickSize, kBrickSize);
    for (int y = 0; y < kBrickSize; ++y)
        for (int x = 0; x < kBrickSize; ++x) {
            BrickTexel b = brickAt(x, y);
            Rgb c;
            switch (role) {
                case TextureRole::Height: c = Rgb(b.height); break;
                case TextureRole::Normal: {
                    // From the same height field by central differences, so shading and parallax agree:
                    // n = normalize(-k dh/dx, -k dh/dy, 1), stored as 0.5 n + 0.5.
                    const float k = 4.0f;
                    float hx = brickAt(x + 1, y).height - brickAt(x - 1, y).height;
                    float hy = brickAt(x, y + 1).height - brickAt(x, y - 1).height;
                    glm::vec3 n = glm::normalize(glm::vec3(-k * hx * 0.5f, -k * hy * 0.5f, 1.0f));
                    c = 0.5f * n + 0.5f;
                    break;
                }
                case TextureRole::Specular: c = Rgb(b.mortar ? 0.1f : 0.6f); break;
                case TextureRole::Diffuse: {
                    float grain = 0.85f + 0.15f * hash01(uint32_t(x), uint32_t(y), 7);
                    if (b.mortar) {
                        c = Rgb(0.62f, 0.6f, 0.56f) * grain;
                    } else {
                        float v = hash01(uint32_t(b.brick_x), uint32_t(b.brick_y), 3);
                        c = Rgb(0.62f + 0.2f * v, 0.25f + 0.08f * v, 0.16f + 0.05f * v) * grain;
                    }
                    break;
                }
            }
            put(img, x, y, c);
        }
    return img;
}

// Tileable value noise: four octaves of smoothly interpolated lattice values.
Image noise() {
    const int size = 256;
    Image img = blank(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            float sum = 0.0f, amp = 0.5f, norm = 0.0f;
            for (int o = 0; o < 4; ++o) {
                int period = 8 << o;  // lattice cells across the tile
                float fx = float(x) * period / size, fy = float(y) * period / size;
                int ix = int(fx), iy = int(fy);
                float tx = fx - ix, ty = fy - iy;
                tx = tx * tx * (3 - 2 * tx);
                ty = ty * ty * (3 - 2 * ty);
                auto v = [&](int i, int j) {
                    return hash01(uint32_t(i % period), uint32_t(j % period), uint32_t(11 + o));
                };
                float a = v(ix, iy) + (v(ix + 1, iy) - v(ix, iy)) * tx;
                float b = v(ix, iy + 1) + (v(ix + 1, iy + 1) - v(ix, iy + 1)) * tx;
                sum += amp * (a + (b - a) * ty);
                norm += amp;
                amp *= 0.5f;
            }
            put(img, x, y, Rgb(sum / norm));
        }
    return img;
}

}  // namespace

std::optional<Image> makeProceduralTexture(const std::string& name, TextureRole role) {
    if (name == "checker") return checker(256, 8, Rgb(1.0f), Rgb(0.0f));
    if (name == "uv_grid") return uvGrid();
    if (name == "bricks") return bricks(role);
    if (name == "noise") return noise();
    return std::nullopt;
}

Image makeMissingTexture() { return checker(64, 8, Rgb(1.0f, 0.0f, 1.0f), Rgb(0.0f)); }

Image makeMipLevelImage(int width, int height, int level) {
    Image img = blank(std::max(width, 1), std::max(height, 1));
    const Rgb c = kMipLevelColors[size_t(std::clamp(level, 0, int(kMipLevelColors.size()) - 1))];
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) put(img, x, y, c);
    return img;
}

glm::vec3 cubeFaceDirection(int face, float s, float t) {
    // The inverse of the GL specification's table 8.19 (major axis, sc, tc).
    const float sc = 2.0f * s - 1.0f, tc = 2.0f * t - 1.0f;
    switch (face) {
        case 0: return glm::normalize(glm::vec3(1.0f, -tc, -sc));   // +X
        case 1: return glm::normalize(glm::vec3(-1.0f, -tc, sc));   // -X
        case 2: return glm::normalize(glm::vec3(sc, 1.0f, tc));     // +Y
        case 3: return glm::normalize(glm::vec3(sc, -1.0f, -tc));   // -Y
        case 4: return glm::normalize(glm::vec3(sc, -tc, 1.0f));    // +Z
        default: return glm::normalize(glm::vec3(-sc, -tc, -1.0f)); // -Z
    }
}

glm::vec3 gradientSkyColor(const glm::vec3& d) {
    // Continuous with a bounded slope everywhere, so that a 128-texel face
    // sampled linearly reproduces it closely: 1 - (1 - y)^3 above the horizon,
    // a quick ease into the ground below.
    const Rgb zenith(0.18f, 0.38f, 0.78f), horizon(0.85f, 0.88f, 0.92f), ground(0.32f, 0.26f, 0.2f);
    const float y = std::clamp(d.y, -1.0f, 1.0f);
    if (y >= 0.0f) {
        const float a = 1.0f - (1.0f - y) * (1.0f - y) * (1.0f - y);
        return glm::mix(horizon, zenith, a);
    }
    const float t = std::min(1.0f, -y * 3.0f);
    return glm::mix(horizon, ground, t * (2.0f - t));
}

std::array<Image, 6> makeGradientSkybox(int size) {
    std::array<Image, 6> faces;
    for (int f = 0; f < 6; ++f) {
        faces[size_t(f)] = blank(size, size);
        for (int row = 0; row < size; ++row)
            for (int x = 0; x < size; ++x) {
                glm::vec3 d = cubeFaceDirection(f, (float(x) + 0.5f) / size, (float(row) + 0.5f) / size);
                put(faces[size_t(f)], x, row, gradientSkyColor(d));
            }
    }
    return faces;
}

}  // namespace sp
