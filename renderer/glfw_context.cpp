#include "renderer/glfw_context.h"

#include <GLFW/glfw3.h>

#include <stdexcept>

#include "renderer/gl_version.h"

namespace volpaint {

struct GlfwContext::Window {
    GLFWwindow* window = nullptr;
    bool initialised = false;
    InputDelta input;
    bool dragging = false;
    double last_x = 0, last_y = 0;
    ~Window() {
        if (window) glfwDestroyWindow(window);
        if (initialised) glfwTerminate();
    }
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
    : window_(std::make_unique<Window>()) {
    if (!glfwInit()) throw std::runtime_error("GLFW: cannot initialise (no display?)");
    window_->initialised = true;
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, kGlVersion.major);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, kGlVersion.minor);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    window_->window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_->window) throw std::runtime_error("GLFW: cannot create a 3.3 core window");
    glfwMakeContextCurrent(window_->window);
    glfwSwapInterval(0);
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
