#include "render/offscreen_target.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "gl/scoped_state.h"

namespace sp {

OffscreenTarget::OffscreenTarget(int width, int height, int samples)
    : width_(width), height_(height), samples_(0) {
    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    samples_ = std::min(samples, int(max_samples));
    if (samples_ < 2) samples_ = 0;

    resolve_color_ = gl::makeRenderbuffer("output colour");
    gl::renderbufferStorage(resolve_color_, GL_RGBA8, width_, height_);
    // 24-bit depth (the course's 2^24 steps) and 8 bits of stencil (the window's selection outline).
    draw_depth_ = gl::makeRenderbuffer("depth and stencil");
    gl::renderbufferStorage(draw_depth_, GL_DEPTH24_STENCIL8, width_, height_, samples_);
    if (samples_) {
        draw_color_ = gl::makeRenderbuffer("multisampled colour");
        gl::renderbufferStorage(draw_color_, GL_RGBA8, width_, height_, samples_);
        draw_fbo_ = gl::FramebufferBuilder("multisampled output")
                        .renderbuffer(GL_COLOR_ATTACHMENT0, draw_color_)
                        .renderbuffer(GL_DEPTH_STENCIL_ATTACHMENT, draw_depth_)
                        .build();
        resolve_fbo_ = gl::FramebufferBuilder("output").renderbuffer(GL_COLOR_ATTACHMENT0, resolve_color_).build();
    } else {
        resolve_fbo_ = gl::FramebufferBuilder("output")
                           .renderbuffer(GL_COLOR_ATTACHMENT0, resolve_color_)
                           .renderbuffer(GL_DEPTH_STENCIL_ATTACHMENT, draw_depth_)
                           .build();
    }
}

void OffscreenTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, samples_ ? draw_fbo_.id() : resolve_fbo_.id());
}

void OffscreenTarget::resolve() const {
    if (!samples_) return;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_.id());
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void OffscreenTarget::present(unsigned fbo) const {
    resolve();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
}

std::vector<uint8_t> readBoundRgb(int width, int height, int x, int y) {
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    std::vector<uint8_t> rgb(size_t(width) * size_t(height) * 3);
    glReadPixels(x, y, width, height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
    // GL's first row is the bottom one; images start at the top.
    const size_t row = size_t(width) * 3;
    std::vector<uint8_t> tmp(row);
    for (int y = 0; y < height / 2; ++y) {
        uint8_t* a = rgb.data() + size_t(y) * row;
        uint8_t* b = rgb.data() + size_t(height - 1 - y) * row;
        std::memcpy(tmp.data(), a, row);
        std::memcpy(a, b, row);
        std::memcpy(b, tmp.data(), row);
    }
    return rgb;
}

std::vector<uint8_t> OffscreenTarget::readRgb() const {
    resolve();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_.id());
    return readBoundRgb(width_, height_);
}

}  // namespace sp
