#include "platform/glfw_window.h"

#include "platform/leak_check.h"

#include <cstdlib>
#include <utility>

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace sp {

namespace {
std::string g_last_error;
void onError(int, const char* message) { g_last_error = message ? message : ""; }
}  // namespace

GlfwWindow::GlfwWindow(const WindowOptions& o) {
    glfwSetErrorCallback(onError);
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!display || !*display) && (!wayland || !*wayland))
        throw NoDisplayError("no display to open a window on (DISPLAY is not set)");
    if (!glfwInit()) throw NoDisplayError("cannot open the display: " + g_last_error);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    // Without MSAA the scene is drawn straight into the window (it needs a
    // depth buffer); with MSAA into an offscreen target that is resolved here.
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_STENCIL_BITS, 8);  // the selection outline masks with it
    glfwWindowHint(GLFW_SAMPLES, 0);
    // A remembered position is set before the window is shown, so that it does not jump.
    glfwWindowHint(GLFW_VISIBLE, o.place ? GLFW_FALSE : GLFW_TRUE);
    window_ = glfwCreateWindow(o.width, o.height, o.title.c_str(), nullptr, nullptr);
    glfwWindowHint(GLFW_VISIBLE, GLFW_TRUE);
    if (window_ && o.place) {
        glfwSetWindowPos(window_, o.x, o.y);
        glfwShowWindow(window_);
    }
    if (!window_) {
        glfwTerminate();
        throw EnvironmentError("cannot create an OpenGL 3.3 core window: " + g_last_error +
                               " (install Mesa: apt-get install libgl1-mesa-dri libglx-mesa0)");
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(o.vsync ? 1 : 0);
    // Installed before Dear ImGui's backend, which chains to them.
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, onKey);
    glfwSetScrollCallback(window_, onScroll);
    glfwSetMouseButtonCallback(window_, onMouseButton);
    glfwSetCursorPosCallback(window_, onCursorPos);
    glfwGetCursorPos(window_, &event_x_, &event_y_);
}

namespace {
class GlfwUploadContext final : public SharedUploadContext {
public:
    explicit GlfwUploadContext(GLFWwindow* w) : window_(w) {}
    ~GlfwUploadContext() override { glfwDestroyWindow(window_); }
    void makeCurrent() override { glfwMakeContextCurrent(window_); }
    void release() override { glfwMakeContextCurrent(nullptr); }

private:
    GLFWwindow* window_;
};
}  // namespace

std::unique_ptr<SharedUploadContext> GlfwWindow::createUploadContext() {
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    GLFWwindow* hidden = glfwCreateWindow(1, 1, "upload", nullptr, window_);
    glfwWindowHint(GLFW_VISIBLE, GLFW_TRUE);
    glfwMakeContextCurrent(window_);  // creating a window may change the current context
    if (!hidden) return nullptr;
    return std::make_unique<GlfwUploadContext>(hidden);
}

void GlfwWindow::onKey(GLFWwindow* w, int key, int, int action, int mods) {
    if (action != GLFW_PRESS) return;
    static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w))->input_.keys_pressed.push_back({key, mods});
}

void GlfwWindow::onScroll(GLFWwindow* w, double, double dy) {
    static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w))->input_.scroll += dy;
}

void GlfwWindow::onCursorPos(GLFWwindow* w, double x, double y) {
    GlfwWindow* self = static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w));
    self->event_x_ = x;
    self->event_y_ = y;
}

void GlfwWindow::onMouseButton(GLFWwindow* w, int button, int action, int) {
    if (action != GLFW_PRESS && action != GLFW_RELEASE) return;
    // Where the cursor was when the button went down or up: the last motion event before it, in event
    // order. glfwGetCursorPos would ask the X server where the pointer is now, which on a loaded machine
    // (a frame later than the events) is already where a drag ended.
    GlfwWindow* self = static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w));
    self->input_.mouse_buttons.push_back({button, action == GLFW_PRESS, self->event_x_, self->event_y_});
}

InputEvents GlfwWindow::takeInput() { return std::exchange(input_, InputEvents{}); }

void GlfwWindow::cursorPosition(double& x, double& y) const { glfwGetCursorPos(window_, &x, &y); }

bool GlfwWindow::mouseButtonDown(int button) const { return glfwGetMouseButton(window_, button) == GLFW_PRESS; }

GlfwWindow::~GlfwWindow() {
    checkLeaksBeforeDriverUnloads();
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
}

std::string GlfwWindow::description() const {
    auto str = [](GLenum e) {
        const GLubyte* s = glGetString(e);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return "GLFW window, OpenGL " + str(GL_VERSION) + ", " + str(GL_RENDERER);
}

bool GlfwWindow::shouldClose() const { return glfwWindowShouldClose(window_); }
void GlfwWindow::cancelClose() { glfwSetWindowShouldClose(window_, GLFW_FALSE); }

WindowPlacement GlfwWindow::placement() const {
    WindowPlacement p;
    glfwGetWindowPos(window_, &p.x, &p.y);
    glfwGetWindowSize(window_, &p.width, &p.height);
    return p;
}

void GlfwWindow::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void GlfwWindow::pollEvents() { glfwPollEvents(); }
void GlfwWindow::waitEvents(double timeout_s) { glfwWaitEventsTimeout(timeout_s); }
void GlfwWindow::swapBuffers() { glfwSwapBuffers(window_); }
void GlfwWindow::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

void GlfwWindow::framebufferSize(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }

float GlfwWindow::framebufferScale() const {
    int fw = 0, fh = 0, ww = 0, wh = 0;
    glfwGetFramebufferSize(window_, &fw, &fh);
    glfwGetWindowSize(window_, &ww, &wh);
    return ww > 0 ? float(fw) / float(ww) : 1.0f;
}

float GlfwWindow::contentScale() const {
    float x = 1.0f, y = 1.0f;
    glfwGetWindowContentScale(window_, &x, &y);
    return std::max(x, y);
}

double GlfwWindow::time() const { return glfwGetTime(); }

}  // namespace sp
