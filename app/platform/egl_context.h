// A headless OpenGL core context through EGL, with no window system: Mesa's
// surfaceless platform first, then an EGL device, then the default display.
// Needs no X server or Wayland; rendering goes to framebuffer objects.
#pragma once

#include <epoxy/egl.h>

#include "platform/gl_context.h"

namespace sp {

class EglContext final : public GlContext {
public:
    // Main: the process's context. Worker: a second one on a thread of its own (the shader watchdog's,
    // render/trial_worker.h), whose end neither terminates the display (a main EglContext may share it)
    // nor runs the sanitizers' leak check (platform/leak_check.h), which runs once, when the main one goes.
    enum class Role { Main, Worker };
    // Throws EnvironmentError when no OpenGL 3.3 core context can be made.
    explicit EglContext(Role role = Role::Main);
    ~EglContext() override;
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    std::string description() const override;

private:
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    std::string platform_;
    Role role_ = Role::Main;
};

}  // namespace sp
