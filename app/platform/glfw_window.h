// The window platform layer: a GLFW window with an OpenGL 3.3 core context
// and the raw input the front end asks for. Knows nothing of shading or UI.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "platform/gl_context.h"

struct GLFWwindow;

namespace sp {

struct WindowOptions {
    int width = 1280;
    int height = 720;
    std::string title = "Shader Playground";
    bool vsync = true;
    bool place = false;   // put the window at (x, y) on the screen (a remembered position)
    int x = 0, y = 0;
};

// Where the window is on the screen and its size, in screen units.
struct WindowPlacement {
    int x = 0, y = 0, width = 0, height = 0;
};

// Raised when there is no display to open a window on.
struct NoDisplayError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Input since the last takeInput(): collected by GLFW callbacks during pollEvents().
struct KeyPress {
    int key;   // GLFW_KEY_*
    int mods;  // GLFW_MOD_* bits
};

// A mouse button pressed or released, where the cursor was (screen units, from the top left).
struct MouseButtonEvent {
    int button;  // GLFW_MOUSE_BUTTON_*
    bool pressed;
    double x, y;
};

struct InputEvents {
    std::vector<KeyPress> keys_pressed;  // in order
    std::vector<MouseButtonEvent> mouse_buttons;  // in order: a click between two frames is a press and a release
    double scroll = 0.0;            // vertical scroll steps
};

class GlfwWindow final : public GlContext {
public:
    // Throws NoDisplayError without a display, EnvironmentError when no
    // OpenGL 3.3 core context can be made.
    explicit GlfwWindow(const WindowOptions& options);
    ~GlfwWindow() override;
    GlfwWindow(const GlfwWindow&) = delete;
    GlfwWindow& operator=(const GlfwWindow&) = delete;

    std::string description() const override;

    GLFWwindow* handle() const { return window_; }
    bool shouldClose() const;
    void requestClose();
    // Withdraws a close the window's close button asked for (the unsaved-changes prompt asks first).
    void cancelClose();
    WindowPlacement placement() const;
    void pollEvents();
    // Sleeps until an event arrives (input, resize, expose, glfwPostEmptyEvent) or `timeout_s` passes.
    void waitEvents(double timeout_s);
    void swapBuffers();
    void setTitle(const std::string& title);

    // In pixels of the framebuffer (HiDPI: may exceed the window's size in screen units).
    void framebufferSize(int& width, int& height) const;
    // Framebuffer pixels per screen unit (cursor positions are in screen units).
    float framebufferScale() const;
    // The monitor's content scale (glfwGetWindowContentScale: 2 on a "200%" display), the larger axis.
    float contentScale() const;
    double time() const;  // seconds since GLFW started; the front end passes it on as an input

    // An invisible 1x1 window whose context shares this one's objects (on this, the main thread);
    // null when the driver refuses one.
    std::unique_ptr<SharedUploadContext> createUploadContext();

    InputEvents takeInput();
    void cursorPosition(double& x, double& y) const;  // screen units, from the top left
    bool mouseButtonDown(int glfw_button) const;

private:
    static void onKey(GLFWwindow* w, int key, int scancode, int action, int mods);
    static void onScroll(GLFWwindow* w, double dx, double dy);
    static void onCursorPos(GLFWwindow* w, double x, double y);
    static void onMouseButton(GLFWwindow* w, int button, int action, int mods);

    GLFWwindow* window_ = nullptr;
    InputEvents input_;
    double event_x_ = 0.0, event_y_ = 0.0;  // the cursor at the last motion event (onCursorPos)
};

}  // namespace sp
