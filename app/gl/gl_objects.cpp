#include "gl/gl_objects.h"

#include <string>

namespace sp::gl {

void label(GLenum kind, GLuint id, std::string_view name) {
    if (epoxy_gl_version() >= 43 || epoxy_has_gl_extension("GL_KHR_debug"))
        glObjectLabel(kind, id, GLsizei(name.size()), name.data());
}

namespace {
// glGen* gives a name; it only becomes an object once bound, and only an
// object can be labelled. So: generate, bind, label, and bind again what the
// caller had bound (`binding` names it), so that making an object changes no state.
template <typename H, typename Gen, typename Bind>
H make(Gen gen, Bind bind, GLenum binding, GLenum kind, std::string_view name) {
    GLint previous = 0;
    glGetIntegerv(binding, &previous);
    GLuint id = 0;
    gen(&id);
    bind(id);
    label(kind, id, name);
    bind(GLuint(previous));
    return H(id);
}
}  // namespace

Buffer makeBuffer(std::string_view name) {
    return make<Buffer>([](GLuint* id) { glGenBuffers(1, id); }, [](GLuint id) { glBindBuffer(GL_ARRAY_BUFFER, id); },
                        GL_ARRAY_BUFFER_BINDING, GL_BUFFER, name);
}

VertexArray makeVertexArray(std::string_view name) {
    return make<VertexArray>([](GLuint* id) { glGenVertexArrays(1, id); }, [](GLuint id) { glBindVertexArray(id); },
                             GL_VERTEX_ARRAY_BINDING, GL_VERTEX_ARRAY, name);
}

Framebuffer makeFramebuffer(std::string_view name) {
    // The draw binding alone: the read binding is not touched.
    return make<Framebuffer>([](GLuint* id) { glGenFramebuffers(1, id); },
                             [](GLuint id) { glBindFramebuffer(GL_DRAW_FRAMEBUFFER, id); }, GL_DRAW_FRAMEBUFFER_BINDING,
                             GL_FRAMEBUFFER, name);
}

Renderbuffer makeRenderbuffer(std::string_view name) {
    return make<Renderbuffer>([](GLuint* id) { glGenRenderbuffers(1, id); },
                              [](GLuint id) { glBindRenderbuffer(GL_RENDERBUFFER, id); }, GL_RENDERBUFFER_BINDING,
                              GL_RENDERBUFFER, name);
}

Texture makeTexture2D(std::string_view name) {
    return make<Texture>([](GLuint* id) { glGenTextures(1, id); }, [](GLuint id) { glBindTexture(GL_TEXTURE_2D, id); },
                         GL_TEXTURE_BINDING_2D, GL_TEXTURE, name);
}

Texture makeTextureCube(std::string_view name) {
    return make<Texture>([](GLuint* id) { glGenTextures(1, id); },
                         [](GLuint id) { glBindTexture(GL_TEXTURE_CUBE_MAP, id); }, GL_TEXTURE_BINDING_CUBE_MAP, GL_TEXTURE,
                         name);
}

Sampler makeSampler(std::string_view name) {
    // A sampler becomes an object when generated; it is never bound to a target.
    GLuint id = 0;
    glGenSamplers(1, &id);
    label(GL_SAMPLER, id, name);
    return Sampler(id);
}

}  // namespace sp::gl
