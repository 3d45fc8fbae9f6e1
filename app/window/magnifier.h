// The window's magnifier ([debug] magnify, Z): the pixels around the cursor,
// each drawn as a magnify x magnify block with no filtering, in an inset
// beside the cursor. Drawn into the default framebuffer after the 3D frame
// and before the panels (a screenshot of the 3D frame does not include it).
#pragma once

#include "gl/gl_objects.h"

namespace sp {

class Magnifier {
public:
    static constexpr int kInset = 240;  // the inset's side, framebuffer pixels

    // (x, y): the cursor in framebuffer pixels, origin bottom-left.
    void draw(int fb_w, int fb_h, int x, int y, int factor);

private:
    gl::Texture texture_;
    gl::Framebuffer fbo_;
    int side_ = 0;  // the copied square's side: kInset / factor
};

}  // namespace sp
