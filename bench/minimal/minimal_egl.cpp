// The smallest plain EGL + OpenGL program that does the benchmark's work:
// one surfaceless context, one FBO, one Phong program, one sphere mesh of
// resolution 256 (131,072 triangles), N frames, readback, one PNG.
// It is the baseline that bench/run_bench.sh compares `playground` with;
// it shares no code with the playground on purpose.
//   minimal_egl OUT.png FRAMES SHADER_DIR
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <stb/stb_image_write.h>

static std::string slurp(const std::string& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

static GLuint compile(GLenum stage, const std::string& src) {
    GLuint s = glCreateShader(stage);
    const char* c = src.c_str();
    glShaderSource(s, 1, &c, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096];
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        std::fprintf(stderr, "%s\n", log);
        std::exit(2);
    }
    return s;
}

int main(int argc, char** argv) {
    if (argc < 4) return 2;
    const int W = 1280, H = 720, frames = std::atoi(argv[2]), res = 256;
    const std::string dir = argv[3];

    EGLDisplay dpy = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    eglInitialize(dpy, nullptr, nullptr);
    eglBindAPI(EGL_OPENGL_API);
    const EGLint cfg_attr[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig cfg;
    EGLint n;
    eglChooseConfig(dpy, cfg_attr, &cfg, 1, &n);
    const EGLint ctx_attr[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext ctx = eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, ctx_attr);
    if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) return 1;

    GLuint fbo, rb[2];
    glGenFramebuffers(1, &fbo);
    glGenRenderbuffers(2, rb);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, W, H);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, W, H);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);

    GLuint prog = glCreateProgram();
    glAttachShader(prog, compile(GL_VERTEX_SHADER, slurp(dir + "/phong.vert")));
    glAttachShader(prog, compile(GL_FRAGMENT_SHADER, slurp(dir + "/phong.frag")));
    glLinkProgram(prog);

    // Sphere grid: interleaved position and normal (the same unit vector).
    std::vector<float> verts;
    std::vector<unsigned> idx;
    for (int j = 0; j <= res; ++j)
        for (int i = 0; i <= res; ++i) {
            float th = float(M_PI) * j / res, ph = 2.0f * float(M_PI) * i / res;
            float r = (j == 0 || j == res) ? 0.0f : std::sin(th), y = j == 0 ? -1.0f : j == res ? 1.0f : -std::cos(th);
            float x = -r * std::sin(ph), z = -r * std::cos(ph);
            verts.insert(verts.end(), {x, y, z, x, y, z});
        }
    for (int j = 0; j < res; ++j)
        for (int i = 0; i < res; ++i) {
            unsigned a = j * (res + 1) + i, b = a + 1, c = a + res + 2, d = a + res + 1;
            idx.insert(idx.end(), {a, b, c, a, c, d});
        }
    GLuint vao, buf[2];
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(2, buf);
    glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
    glBufferData(GL_ARRAY_BUFFER, verts.size() * 4, verts.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buf[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, idx.size() * 4, idx.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 24, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<void*>(12));

    glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 3), glm::vec3(0), glm::vec3(0, 1, 0));
    glm::mat4 proj = glm::perspective(glm::radians(50.0f), float(W) / H, 0.1f, 100.0f);
    glm::mat4 model(1.0f);
    glm::mat3 normal_matrix(1.0f);
    glUseProgram(prog);
    glUniformMatrix4fv(glGetUniformLocation(prog, "model"), 1, GL_FALSE, glm::value_ptr(model));
    glUniformMatrix4fv(glGetUniformLocation(prog, "view"), 1, GL_FALSE, glm::value_ptr(view));
    glUniformMatrix4fv(glGetUniformLocation(prog, "projection"), 1, GL_FALSE, glm::value_ptr(proj));
    glUniformMatrix3fv(glGetUniformLocation(prog, "normal_matrix"), 1, GL_FALSE, glm::value_ptr(normal_matrix));
    glUniform3f(glGetUniformLocation(prog, "camera_position"), 0, 0, 3);
    glUniform3f(glGetUniformLocation(prog, "light_position"), 2, 2, 3);
    glUniform3f(glGetUniformLocation(prog, "light_color"), 1, 1, 1);
    glUniform3f(glGetUniformLocation(prog, "material_color"), 0.8f, 0.5f, 0.3f);
    glUniform4f(glGetUniformLocation(prog, "material"), 0.1f, 0.7f, 0.5f, 64.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glViewport(0, 0, W, H);
    for (int f = 0; f < frames; ++f) {
        glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDrawElements(GL_TRIANGLES, GLsizei(idx.size()), GL_UNSIGNED_INT, nullptr);
        glFlush();  // as the playground does: submit each frame, the readback waits
    }
    std::vector<unsigned char> px(size_t(W) * H * 3);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RGB, GL_UNSIGNED_BYTE, px.data());
    stbi_flip_vertically_on_write(1);
    return stbi_write_png(argv[1], W, H, 3, px.data(), W * 3) ? 0 : 1;
}
