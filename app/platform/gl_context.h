// The platform side of rendering: something that makes a GL context current.
// Two implementations, the headless EGL one (egl_context.h) and, for the
// window, GLFW's. Neither knows anything of shading.
#pragma once

#include <stdexcept>
#include <string>

namespace sp {

// The environment cannot give us GL: missing driver, no EGL display, ...
// Headless mode exits 1 on it; the message says what to install or check.
struct EnvironmentError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class GlContext {
public:
    virtual ~GlContext() = default;
    virtual std::string description() const = 0;  // API, version, renderer
};

}  // namespace sp
