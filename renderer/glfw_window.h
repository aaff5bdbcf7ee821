#pragma once
// The GLFW start-up both windows share, the trainer's (Dear ImGui) and the renderer's: initialise
// GLFW with an error callback, open a window with an OpenGL 3.3 core context and make it current;
// undone in reverse when destroyed. Its own small library (volpaint_glfw), so the trainer gets it
// without the renderer's OSMesa, whose gl* entry points would shadow libOpenGL's.
#include <memory>
#include <string>

struct GLFWwindow;

namespace volpaint {

struct GlfwWindowOptions {
    int width = 1280, height = 800;
    std::string title = "volpaint";
    int swap_interval = 1;  // 1: wait for the display's refresh; 0: present at once
};

// GLFW is process-wide state: glfwTerminate closes every window, so only one GlfwWindow may live
// at a time (both programs open exactly one).
class GlfwWindow {
  public:
    // Throws std::runtime_error carrying GLFW's own reason, e.g. "cannot initialise GLFW: X11: The
    // DISPLAY environment variable is missing".
    explicit GlfwWindow(const GlfwWindowOptions& options);
    ~GlfwWindow();
    GlfwWindow(const GlfwWindow&) = delete;
    GlfwWindow& operator=(const GlfwWindow&) = delete;

    GLFWwindow* handle() const { return window_.get(); }

  private:
    // glfwInit with the error callback installed first (so a failing init is explained), and
    // glfwTerminate with the previous callback restored.
    struct Library {
        Library();
        ~Library();
        Library(const Library&) = delete;
        Library& operator=(const Library&) = delete;
        void (*previous_callback)(int, const char*) = nullptr;
    };
    struct DestroyWindow {
        void operator()(GLFWwindow* window) const;
    };

    Library library_;  // declared first: outlives the window
    std::unique_ptr<GLFWwindow, DestroyWindow> window_;
};

}  // namespace volpaint
