#include "window/magnifier.h"

#include <algorithm>

#include "gl/scoped_state.h"

namespace sp {

void Magnifier::draw(int fb_w, int fb_h, int x, int y, int factor) {
    if (factor < 2 || fb_w < kInset + 8 || fb_h < kInset + 8) return;
    const int side = std::max(1, kInset / factor);
    if (!texture_.id() || side != side_) {
        texture_ = gl::makeTexture2D("magnifier");
        glBindTexture(GL_TEXTURE_2D, texture_.id());
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, side, side, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glBindTexture(GL_TEXTURE_2D, 0);
        fbo_ = gl::FramebufferBuilder("magnifier").texture(GL_COLOR_ATTACHMENT0, texture_.id()).build();
        side_ = side;
    }
    // The square around the cursor, kept inside the frame.
    const int sx = std::clamp(x - side / 2, 0, fb_w - side), sy = std::clamp(y - side / 2, 0, fb_h - side);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glBindTexture(GL_TEXTURE_2D, texture_.id());
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, sx, sy, side, side);
    glBindTexture(GL_TEXTURE_2D, 0);
    // The inset below and right of the cursor, or on the other side where it would leave the frame.
    const int gap = 24, size = side * factor;
    int dx = x + gap, dy = y - gap - size;
    if (dx + size + 2 > fb_w) dx = x - gap - size;
    if (dy - 2 < 0) dy = y + gap;
    dx = std::clamp(dx, 2, fb_w - size - 2);
    dy = std::clamp(dy, 2, fb_h - size - 2);
    // A two-pixel frame, then the pixels, each factor x factor (GL_NEAREST).
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glEnable(GL_SCISSOR_TEST);
    glScissor(dx - 2, dy - 2, size + 4, size + 4);
    glClearColor(0.95f, 0.85f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.id());
    glBlitFramebuffer(0, 0, side, side, dx, dy, dx + size, dy + size, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace sp
