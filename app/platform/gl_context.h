// The platform side of rendering: something that makes a GL context current.
// Two implementations, the headless EGL one (egl_context.h) and, for the
// window, GLFW's. Neither knows anything of shading.
#pragma once

#include <memory>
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

// A headless context of its own (EglContext's Role::Worker, platform/egl_context.h), made current on
// the calling thread, for a worker (the shader watchdog's): without EGL's headers, which bring X11's
// macros into whatever includes them. Throws EnvironmentError.
std::unique_ptr<GlContext> makeWorkerContext();

// A second context sharing the first one's objects (buffers, textures), made
// current on a worker thread to upload there: a large mesh's buffers cost
// llvmpipe about 3 ms per MB to allocate, which must not stall the frames.
// One thread at a time may hold it (the user locks).
class SharedUploadContext {
public:
    virtual ~SharedUploadContext() = default;
    virtual void makeCurrent() = 0;  // on the calling thread
    virtual void release() = 0;      // no context current on the calling thread
};

}  // namespace sp
