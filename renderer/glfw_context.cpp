#include "renderer/glfw_context.h"

#include <GLFW/glfw3.h>

#include <utility>

#include "renderer/glfw_window.h"

namespace volpaint {

struct GlfwContext::Window {
    explicit Window(const GlfwWindowOptions& options) : glfw(options) {}
    GlfwWindow glfw;
    GLFWwindow* window = glfw.handle();
    InputDelta input;
    PointerTracker pointer;
};

std::optional<ViewKey> view_key_for_glfw_key(int key) {
    switch (key) {
        case GLFW_KEY_ESCAPE:
            return ViewKey::Quit;
        case GLFW_KEY_F1:
            return ViewKey::ToggleHelp;
        default:
            return std::nullopt;  // printable keys come through the character callback
    }
}

namespace {
GlfwContext::Window& state_of(GLFWwindow* w) {
    return *static_cast<GlfwContext::Window*>(glfwGetWindowUserPointer(w));
}

// No glfwGetCursorPos here: it reports where the cursor is now, not where it was pressed.
void on_button(GLFWwindow* w, int button, int action, int) {
    if (button != GLFW_MOUSE_BUTTON_LEFT && button != GLFW_MOUSE_BUTTON_RIGHT) return;
    const PointerButton which =
        button == GLFW_MOUSE_BUTTON_LEFT ? PointerButton::Orbit : PointerButton::Cut;
    auto& s = state_of(w);
    if (action == GLFW_PRESS)
        s.pointer.press(which);
    else
        s.pointer.release(which);
}

void on_cursor(GLFWwindow* w, double x, double y) {
    auto& s = state_of(w);
    s.pointer.move(x, y, s.input);
}

void on_char(GLFWwindow* w, unsigned codepoint) {
    if (const auto key = view_key_for_char(codepoint)) state_of(w).input.keys.push_back(*key);
}

void on_key(GLFWwindow* w, int key, int /*scancode*/, int action, int /*mods*/) {
    if (action == GLFW_RELEASE) return;
    if (const auto k = view_key_for_glfw_key(key)) state_of(w).input.keys.push_back(*k);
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
    glfwSetCharCallback(window_->window, on_char);
    glfwSetKeyCallback(window_->window, on_key);
    double x = 0, y = 0;  // where a drag starts if the first press comes before any motion
    glfwGetCursorPos(window_->window, &x, &y);
    window_->pointer.move(x, y, window_->input);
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
    return std::exchange(window_->input, {});
}

void GlfwContext::set_title(const std::string& title) {
    glfwSetWindowTitle(window_->window, title.c_str());
}

void GlfwContext::make_current() {
    glfwMakeContextCurrent(window_->window);
}

}  // namespace volpaint
