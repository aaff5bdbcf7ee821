#include "renderer/glfw_window.h"

#include <GLFW/glfw3.h>

#include <stdexcept>
#include <utility>

#include "renderer/gl_version.h"

namespace volpaint {

namespace {

// GLFW's error callback has no user pointer, so its reason must wait where a plain function can
// reach it: the last error of this thread. Thread-local, not shared, because GLFW reports an error
// on the thread whose call failed, which is the thread that goes on to read it; no lock needed.
std::string& last_error() {
    thread_local std::string text;
    return text;
}

void record_error(int /*code*/, const char* description) {
    last_error() = description ? description : "";
}

// Forgets an error an earlier, successful call left (GLFW reports some it recovers from).
void clear_error() {
    last_error().clear();
}

std::runtime_error failure(const std::string& what) {
    std::string reason = std::exchange(last_error(), {});
    return std::runtime_error(what + ": " + (reason.empty() ? "GLFW gave no reason" : reason));
}

}  // namespace

GlfwWindow::Library::Library() : previous_callback(glfwSetErrorCallback(record_error)) {
    clear_error();
    if (!glfwInit()) {
        glfwSetErrorCallback(previous_callback);  // no destructor runs for a throwing constructor
        throw failure("cannot initialise GLFW");
    }
}

GlfwWindow::Library::~Library() {
    glfwTerminate();
    glfwSetErrorCallback(previous_callback);
}

void GlfwWindow::DestroyWindow::operator()(GLFWwindow* window) const {
    glfwDestroyWindow(window);
}

GlfwWindow::GlfwWindow(const GlfwWindowOptions& options) {
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, kGlVersion.major);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, kGlVersion.minor);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    clear_error();
    window_.reset(
        glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr));
    if (!window_)
        throw failure(std::string("cannot open a window with an OpenGL ")
                          .append(gl_version_text())
                          .append(" core context"));
    glfwMakeContextCurrent(window_.get());
    glfwSwapInterval(options.swap_interval);
}

GlfwWindow::~GlfwWindow() = default;

}  // namespace volpaint
