#include "gl/scoped_state.h"

#include <cstdio>
#include <stdexcept>

namespace sp::gl {

ScopedFramebuffer::ScopedFramebuffer(GLuint framebuffer) {
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
}

ScopedFramebuffer::~ScopedFramebuffer() {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(draw_));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read_));
}

ScopedViewport::ScopedViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
    glGetIntegerv(GL_VIEWPORT, saved_);
    glViewport(x, y, width, height);
}

ScopedViewport::~ScopedViewport() { glViewport(saved_[0], saved_[1], saved_[2], saved_[3]); }

ScopedProgram::ScopedProgram(GLuint program) {
    glGetIntegerv(GL_CURRENT_PROGRAM, &previous_);
    glUseProgram(program);
}

ScopedProgram::~ScopedProgram() { glUseProgram(GLuint(previous_)); }

namespace {
GLenum bindingOf(GLenum target) {
    switch (target) {
        case GL_TEXTURE_CUBE_MAP: return GL_TEXTURE_BINDING_CUBE_MAP;
        case GL_TEXTURE_2D_MULTISAMPLE: return GL_TEXTURE_BINDING_2D_MULTISAMPLE;
        default: return GL_TEXTURE_BINDING_2D;
    }
}
}  // namespace

ScopedTexture::ScopedTexture(GLenum unit, GLenum target, GLuint texture) : unit_(unit), target_(target) {
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active_);
    glActiveTexture(unit);
    glGetIntegerv(bindingOf(target), &previous_);
    glBindTexture(target, texture);
}

ScopedTexture::~ScopedTexture() {
    glActiveTexture(unit_);
    glBindTexture(target_, GLuint(previous_));
    glActiveTexture(GLenum(active_));
}

FramebufferBuilder& FramebufferBuilder::renderbuffer(GLenum attachment, const Renderbuffer& rb) {
    attachments_.push_back({attachment, false, rb.id()});
    return *this;
}

FramebufferBuilder& FramebufferBuilder::texture(GLenum attachment, GLuint texture_2d) {
    attachments_.push_back({attachment, true, texture_2d});
    return *this;
}

Framebuffer FramebufferBuilder::build() const {
    Framebuffer fbo = makeFramebuffer(label_);
    ScopedFramebuffer bound(fbo.id());
    std::vector<GLenum> colours;
    for (const Attachment& a : attachments_) {
        if (a.is_texture) glFramebufferTexture2D(GL_FRAMEBUFFER, a.point, GL_TEXTURE_2D, a.id, 0);
        else glFramebufferRenderbuffer(GL_FRAMEBUFFER, a.point, GL_RENDERBUFFER, a.id);
        if (a.point >= GL_COLOR_ATTACHMENT0 && a.point <= GL_COLOR_ATTACHMENT15) colours.push_back(a.point);
    }
    // Every colour attachment is drawn into, in the order given (fragment output i to the i-th).
    if (colours.size() > 1) glDrawBuffers(GLsizei(colours.size()), colours.data());
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        char hex[16];
        std::snprintf(hex, sizeof hex, "0x%04x", unsigned(status));
        throw std::runtime_error("the " + label_ + " framebuffer is incomplete (status " + hex + ")");
    }
    return fbo;
}

void renderbufferStorage(const Renderbuffer& rb, GLenum format, GLsizei width, GLsizei height, GLsizei samples) {
    GLint previous = 0;
    glGetIntegerv(GL_RENDERBUFFER_BINDING, &previous);
    glBindRenderbuffer(GL_RENDERBUFFER, rb.id());
    if (samples >= 2) glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
    else glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, GLuint(previous));
}

}  // namespace sp::gl
