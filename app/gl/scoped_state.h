// GL state for the length of a scope: each type binds or sets one piece of state and puts back what
// was there before, so that a pass (a trial draw, picking, the probe, an offscreen ImGui layer) never
// leaves the caller's framebuffer, viewport, program or texture changed. And one way to assemble a
// framebuffer, checked for completeness.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <epoxy/gl.h>

#include "gl/gl_objects.h"

namespace sp::gl {

// Both framebuffer bindings (a caller may read from one framebuffer while drawing into another).
class ScopedFramebuffer {
public:
    explicit ScopedFramebuffer(GLuint framebuffer);
    ~ScopedFramebuffer();
    ScopedFramebuffer(const ScopedFramebuffer&) = delete;
    ScopedFramebuffer& operator=(const ScopedFramebuffer&) = delete;

private:
    GLint draw_ = 0, read_ = 0;
};

class ScopedViewport {
public:
    ScopedViewport(GLint x, GLint y, GLsizei width, GLsizei height);
    ~ScopedViewport();
    ScopedViewport(const ScopedViewport&) = delete;
    ScopedViewport& operator=(const ScopedViewport&) = delete;

private:
    GLint saved_[4] = {0, 0, 0, 0};
};

class ScopedProgram {
public:
    explicit ScopedProgram(GLuint program);
    ~ScopedProgram();
    ScopedProgram(const ScopedProgram&) = delete;
    ScopedProgram& operator=(const ScopedProgram&) = delete;

private:
    GLint previous_ = 0;
};

// A texture bound to `target` on texture unit `unit` (GL_TEXTURE0 + n); the unit's binding and the
// active unit are put back.
class ScopedTexture {
public:
    ScopedTexture(GLenum unit, GLenum target, GLuint texture);
    ~ScopedTexture();
    ScopedTexture(const ScopedTexture&) = delete;
    ScopedTexture& operator=(const ScopedTexture&) = delete;

private:
    GLenum unit_, target_;
    GLint active_ = 0, previous_ = 0;
};

// Assembles a framebuffer from renderbuffers and textures (several colour attachments are each
// drawn into, in the order given), checks that it is complete, and leaves the caller's framebuffer
// binding as it was. build() throws std::runtime_error naming the
// framebuffer and the status when the driver says it is incomplete.
class FramebufferBuilder {
public:
    explicit FramebufferBuilder(std::string label) : label_(std::move(label)) {}
    FramebufferBuilder& renderbuffer(GLenum attachment, const Renderbuffer& rb);
    FramebufferBuilder& texture(GLenum attachment, GLuint texture_2d);
    Framebuffer build() const;

private:
    struct Attachment {
        GLenum point;
        bool is_texture;
        GLuint id;
    };
    std::string label_;
    std::vector<Attachment> attachments_;
};

// Storage for a renderbuffer (multisampled when samples >= 2); the caller's binding is kept.
void renderbufferStorage(const Renderbuffer& rb, GLenum format, GLsizei width, GLsizei height, GLsizei samples = 0);

}  // namespace sp::gl
