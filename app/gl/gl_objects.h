// GL objects as small RAII types: copy deleted, move allowed, deleted with the
// owner. Each is labelled (glObjectLabel) so GL debug output names it.
#pragma once

#include <string_view>
#include <utility>

#include <epoxy/gl.h>

namespace sp::gl {

// One GL name and the function that deletes it.
template <void (*Delete)(GLuint)>
class Handle {
public:
    Handle() = default;
    explicit Handle(GLuint id) : id_(id) {}
    ~Handle() { reset(); }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
    Handle& operator=(Handle&& o) noexcept {
        if (this != &o) {
            reset();
            id_ = std::exchange(o.id_, 0);
        }
        return *this;
    }
    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset() {
        if (id_) Delete(id_);
        id_ = 0;
    }

private:
    GLuint id_ = 0;
};

namespace detail {
inline void deleteBuffer(GLuint id) { glDeleteBuffers(1, &id); }
inline void deleteVertexArray(GLuint id) { glDeleteVertexArrays(1, &id); }
inline void deleteFramebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
inline void deleteRenderbuffer(GLuint id) { glDeleteRenderbuffers(1, &id); }
inline void deleteTexture(GLuint id) { glDeleteTextures(1, &id); }
inline void deleteShader(GLuint id) { glDeleteShader(id); }
inline void deleteProgram(GLuint id) { glDeleteProgram(id); }
inline void deleteSampler(GLuint id) { glDeleteSamplers(1, &id); }
}  // namespace detail

using Buffer = Handle<detail::deleteBuffer>;
using VertexArray = Handle<detail::deleteVertexArray>;
using Framebuffer = Handle<detail::deleteFramebuffer>;
using Renderbuffer = Handle<detail::deleteRenderbuffer>;
using Texture = Handle<detail::deleteTexture>;
using Shader = Handle<detail::deleteShader>;
using Program = Handle<detail::deleteProgram>;
using Sampler = Handle<detail::deleteSampler>;

// Factories: the only places that call glGen* / glCreate*.
Buffer makeBuffer(std::string_view label);
VertexArray makeVertexArray(std::string_view label);
Framebuffer makeFramebuffer(std::string_view label);
Renderbuffer makeRenderbuffer(std::string_view label);
Texture makeTexture2D(std::string_view label);
Texture makeTextureCube(std::string_view label);
Sampler makeSampler(std::string_view label);

// Names an object in GL debug output, where the driver supports labels.
void label(GLenum kind, GLuint id, std::string_view name);

}  // namespace sp::gl
