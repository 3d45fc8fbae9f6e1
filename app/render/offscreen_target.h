// An offscreen framebuffer to render into and read back: RGBA8 colour and a
// 24-bit depth buffer with 8 stencil bits, optionally multisampled and
// resolved by a blit.
#pragma once

#include <cstdint>
#include <vector>

#include "gl/gl_objects.h"

namespace sp {

// The pixels of the bound read framebuffer's colour buffer (0,0)-(width,height)
// as RGB8, top row first.
std::vector<uint8_t> readBoundRgb(int width, int height, int x = 0, int y = 0);

class OffscreenTarget {
public:
    // Throws std::runtime_error when the framebuffer is incomplete. `samples`
    // is clamped to GL_MAX_SAMPLES; samples() tells what was used.
    OffscreenTarget(int width, int height, int samples);

    void bind() const;  // for drawing
    GLuint drawFramebuffer() const { return samples_ ? draw_fbo_.id() : resolve_fbo_.id(); }  // what bind() binds
    int width() const { return width_; }
    int height() const { return height_; }
    int samples() const { return samples_; }

    // Resolves if multisampled, then the pixels as RGB8, top row first.
    std::vector<uint8_t> readRgb() const;

    // Resolves if multisampled and copies the image to framebuffer `fbo`
    // (0: the window's), over (0,0)-(width,height).
    void present(unsigned fbo) const;

private:
    void resolve() const;
    int width_, height_, samples_;
    gl::Framebuffer draw_fbo_, resolve_fbo_;
    gl::Renderbuffer draw_color_, draw_depth_, resolve_color_;
};

}  // namespace sp
