#include "platform/egl_context.h"

#include "platform/leak_check.h"

#include <cstring>
#include <string>
#include <vector>

#include <epoxy/gl.h>

namespace sp {

namespace {

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

const char* kInstallHint =
    "install Mesa's EGL and GL drivers (Debian: apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri) "
    "or check that the GPU driver provides EGL";

}  // namespace

EglContext::EglContext(Role role) : role_(role) {
    const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    // The surfaceless platform needs no display server at all; the device
    // platform is what NVIDIA's driver offers headless.
    if (hasExtension(client_ext, "EGL_MESA_platform_surfaceless")) {
        display_ = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        platform_ = "surfaceless";
    }
    if (display_ == EGL_NO_DISPLAY && hasExtension(client_ext, "EGL_EXT_platform_device")) {
        EGLDeviceEXT devices[8];
        EGLint count = 0;
        if (eglQueryDevicesEXT(8, devices, &count) && count > 0) {
            display_ = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
            platform_ = "device";
        }
    }
    if (display_ == EGL_NO_DISPLAY) throw EnvironmentError(std::string("no headless EGL display: ") + kInstallHint);
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor))
        throw EnvironmentError("eglInitialize failed on the " + platform_ + " platform: " + kInstallHint);
    if (!eglBindAPI(EGL_OPENGL_API)) throw EnvironmentError("this EGL has no desktop OpenGL API: " + std::string(kInstallHint));

    const char* display_ext = eglQueryString(display_, EGL_EXTENSIONS);
    if (!hasExtension(display_ext, "EGL_KHR_surfaceless_context"))
        throw EnvironmentError("EGL lacks EGL_KHR_surfaceless_context: " + std::string(kInstallHint));

    const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint num_configs = 0;
    bool no_config_needed = hasExtension(display_ext, "EGL_KHR_no_config_context");
    if (!eglChooseConfig(display_, config_attribs, &config, 1, &num_configs) || num_configs == 0) {
        if (!no_config_needed) throw EnvironmentError("no EGL config supports OpenGL: " + std::string(kInstallHint));
        config = EGL_NO_CONFIG_KHR;
    }
    // Ask for 4.5 core, settle for 3.3 core.
    for (auto [maj, min] : {std::pair{4, 5}, std::pair{3, 3}}) {
        const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, maj, EGL_CONTEXT_MINOR_VERSION, min,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
        context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, ctx_attribs);
        if (context_ != EGL_NO_CONTEXT) break;
    }
    if (context_ == EGL_NO_CONTEXT)
        throw EnvironmentError("cannot create an OpenGL 3.3 core context through EGL: " + std::string(kInstallHint));
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
        throw EnvironmentError("eglMakeCurrent without a surface failed: " + std::string(kInstallHint));
}

EglContext::~EglContext() {
    if (display_ != EGL_NO_DISPLAY) {
        if (role_ == Role::Main) checkLeaksBeforeDriverUnloads();
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
        // A worker's display may be the main context's too (two surfaceless contexts of one process):
        // terminating it would take the other's from under it.
        if (role_ == Role::Main) eglTerminate(display_);
    }
}

std::unique_ptr<GlContext> makeWorkerContext() { return std::make_unique<EglContext>(EglContext::Role::Worker); }

std::string EglContext::description() const {
    auto str = [](GLenum e) {
        const GLubyte* s = glGetString(e);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return "EGL " + platform_ + ", OpenGL " + str(GL_VERSION) + ", " + str(GL_RENDERER);
}

}  // namespace sp
