#include "renderer/glfw_context.h"

#include <GLFW/glfw3.h>

#include "renderer/glfw_window.h"

namespace volpaint {

struct GlfwContext::Window {
    explicit Window(const GlfwWindowOptions& options) : glfw(options) {}
    GlfwWindow glfw;
    GLFWwindow* window = glfw.handle();
    InputDelta input;
    bool dragging = false;
    double last_x = 0, last_y = 0;
};

namespace {
GlfwContext::Window& state_of(GLFWwindow* w) {
    return *static_cast<GlfwContext::Window*>(glfwGetWindowUserPointer(w));
}

void on_button(GLFWwindow* w, int button, int action, int) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    auto& s = state_of(w);
    s.dragging = action == GLFW_PRESS;
    glfwGetCursorPos(w, &s.last_x, &s.last_y);
}

void on_cursor(GLFWwindow* w, double x, double y) {
    auto& s = state_of(w);
    if (!s.dragging) return;
    s.input.drag_x += x - s.last_x;
    s.input.drag_y += y - s.last_y;
    s.last_x = x;
    s.last_y = y;
}

void on_scroll(GLFWwindow* w, double, double dy) {
    state_of(w).input.scroll += dy;
}
}  // namespace

GlfwContext::GlfwContext(int width, int height, const std::string& title)
    // No vertical sync: the frame loop paces itself (--frame-interval) and times its frames.
    : window_(std::make_unique<Window>(GlfwWindowOptions{
          .width = width, .height = height, .title = title, .swap_interval = 0})) {
    glfwSetWindowUserPointer(window_->window, window_.get());
    glfwSetMouseButtonCallback(window_->window, on_button);
    glfwSetCursorPosCallback(window_->window, on_cursor);
    glfwSetScrollCallback(window_->window, on_scroll);
    gl_ = load_gl_functions(
        [](const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); });
}

GlfwContext::~GlfwContext() = default;

int GlfwContext::width() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_->window, &w, &h);
    return w;
}

int GlfwContext::height() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_->window, &w, &h);
    return h;
}

void GlfwContext::present() {
    glfwSwapBuffers(window_->window);
}

bool GlfwContext::poll_events() {
    glfwPollEvents();
    return !glfwWindowShouldClose(window_->window);
}

InputDelta GlfwContext::take_input() {
    InputDelta d = window_->input;
    window_->input = {};
    return d;
}

void GlfwContext::set_title(const std::string& title) {
    glfwSetWindowTitle(window_->window, title.c_str());
}

void GlfwContext::make_current() {
    glfwMakeContextCurrent(window_->window);
}

}  // namespace volpaint
