#include "gl/gl_objects.h"

#include <string>

namespace sp::gl {

void label(GLenum kind, GLuint id, std::string_view name) {
    if (epoxy_gl_version() >= 43 || epoxy_has_gl_extension("GL_KHR_debug"))
        glObjectLabel(kind, id, GLsizei(name.size()), name.data());
}

Buffer makeBuffer(std::string_view name) {
    GLuint id = 0;
    glGenBuffers(1, &id);
    // A buffer name only becomes an object once bound; bind so it can be labelled.
    glBindBuffer(GL_ARRAY_BUFFER, id);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    label(GL_BUFFER, id, name);
    return Buffer(id);
}

VertexArray makeVertexArray(std::string_view name) {
    GLuint id = 0;
    glGenVertexArrays(1, &id);
    glBindVertexArray(id);
    glBindVertexArray(0);
    label(GL_VERTEX_ARRAY, id, name);
    return VertexArray(id);
}

Framebuffer makeFramebuffer(std::string_view name) {
    GLuint id = 0;
    glGenFramebuffers(1, &id);
    glBindFramebuffer(GL_FRAMEBUFFER, id);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    label(GL_FRAMEBUFFER, id, name);
    return Framebuffer(id);
}

Renderbuffer makeRenderbuffer(std::string_view name) {
    GLuint id = 0;
    glGenRenderbuffers(1, &id);
    glBindRenderbuffer(GL_RENDERBUFFER, id);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    label(GL_RENDERBUFFER, id, name);
    return Renderbuffer(id);
}

Texture makeTexture2D(std::string_view name) {
    GLuint id = 0;
    glGenTextures(1, &id);
    glBindTexture(GL_TEXTURE_2D, id);
    glBindTexture(GL_TEXTURE_2D, 0);
    label(GL_TEXTURE, id, name);
    return Texture(id);
}

}  // namespace sp::gl
