// Textures made in code at start-up, so every preset works with no files.
// All are tileable (texel 0 meets texel N-1), bottom row first.
#pragma once

#include <array>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "texture/image.h"

namespace sp {

// What a texture slot asks for; the bricks' three maps belong together.
enum class TextureRole { Diffuse, Normal, Height, Specular };

// "checker" (256^2, 8x8 cells of 32 texels, white and black, cell (0,0) at
// the bottom-left is white), "uv_grid" (512^2, 8x8 cells of 64 texels, each
// labelled column letter A..H from the left and row number 1..8 from the
// bottom, so A1 is the bottom-left, with a hue per column), "bricks" (512^2:
// for the Diffuse/Specular role the colour, for Normal the tangent-space
// normal map and for Height the height map, all of one layout), "noise"
// (256^2 tileable value noise). Null for any other name.
std::optional<Image> makeProceduralTexture(const std::string& name, TextureRole role);

// The magenta-black checker shown in place of a texture that failed to load.
Image makeMissingTexture();

// The colours of the "mip_levels" debug view: level i is kMipLevelColors[i]
// (levels past the end repeat the last). Distinct in every channel pattern.
inline constexpr std::array<glm::vec3, 12> kMipLevelColors = {{
    {1.0f, 0.0f, 0.0f},   // 0 red
    {1.0f, 1.0f, 0.0f},   // 1 yellow
    {0.0f, 1.0f, 0.0f},   // 2 green
    {0.0f, 1.0f, 1.0f},   // 3 cyan
    {0.0f, 0.0f, 1.0f},   // 4 blue
    {1.0f, 0.0f, 1.0f},   // 5 magenta
    {1.0f, 1.0f, 1.0f},   // 6 white
    {0.5f, 0.5f, 0.5f},   // 7 grey
    {1.0f, 0.5f, 0.0f},   // 8 orange
    {0.5f, 0.0f, 1.0f},   // 9 purple
    {0.0f, 0.5f, 0.0f},   // 10 dark green
    {0.0f, 0.0f, 0.0f},   // 11 black
}};

// One level of the "mip_levels" texture: width x height filled with the colour of `level`.
Image makeMipLevelImage(int width, int height, int level);

// The "gradient" skybox: the six cube faces in GL order (+X, -X, +Y, -Y, +Z, -Z),
// `size` texels square, rows in upload order (t = 0 first, as cube map files
// are stored top row first), coloured by direction (gradientSkyColor): zenith
// blue through a pale horizon to a brown ground.
std::array<Image, 6> makeGradientSkybox(int size);
// The colour the gradient sky has in unit direction d (what the faces sample).
glm::vec3 gradientSkyColor(const glm::vec3& d);
// The direction of texel centre (s, t) in [0,1]^2 of cube face `face`, by the
// GL specification's table of major axes (s to the right, t downward as seen from inside).
glm::vec3 cubeFaceDirection(int face, float s, float t);

}  // namespace sp
