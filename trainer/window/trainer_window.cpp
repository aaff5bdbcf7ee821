#include "trainer/window/trainer_window.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <filesystem>
#include <utility>

#include "renderer/gl_version.h"

namespace volpaint {

namespace {

// Debian's fonts-dejavu-core; without it, Dear ImGui's own bitmap font, scaled.
constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr float kFontPixels = 15;  // at scale 1: about the size of the desktop's UI text

template <class Events>
Events& events_of(GLFWwindow* window) {
    return *static_cast<Events*>(glfwGetWindowUserPointer(window));
}

}  // namespace

TrainerWindow::TrainerWindow(int width, int height, float ui_scale)
    : glfw_({.width = width, .height = height, .title = "volpaint trainer", .swap_interval = 1}),
      fixed_scale_(ui_scale) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; no imgui.ini beside the data
    // The backend's own callbacks would write keys and buttons straight into Dear ImGui; ours
    // queue them (the wheel too) and pass on only what needs no order (text, focus, monitors).
    ImGui_ImplGlfw_InitForOpenGL(glfw_.handle(), false);
    ImGui_ImplOpenGL3_Init(glsl_version_line().c_str());
    install_callbacks();
    apply_scale(wanted_scale(), false);
}

TrainerWindow::~TrainerWindow() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

float TrainerWindow::wanted_scale() const {
    if (fixed_scale_ > 0) return fixed_scale_;
    float x = 1, y = 1;
    glfwGetWindowContentScale(glfw_.handle(), &x, &y);
    // Halves are as fine as monitors get; rounding keeps a 1.04 from rebuilding the fonts.
    return std::clamp(std::round(std::max(x, y) * 4) / 4, 1.0f, 4.0f);
}

void TrainerWindow::apply_scale(float scale, bool rebuild_texture) {
    scale_ = scale;
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    io.FontGlobalScale = 1;
    if (std::filesystem::exists(kFontPath)) {
        io.Fonts->AddFontFromFileTTF(kFontPath, std::round(kFontPixels * scale));
    } else {
        io.Fonts->AddFontDefault();
        io.FontGlobalScale = scale;
    }
    if (rebuild_texture) {
        ImGui_ImplOpenGL3_DestroyFontsTexture();
        ImGui_ImplOpenGL3_CreateFontsTexture();
    }
    ImGuiStyle style;
    ImGui::StyleColorsDark(&style);
    style.ScaleAllSizes(scale);
    ImGui::GetStyle() = style;
}

void TrainerWindow::install_callbacks() {
    GLFWwindow* w = glfw_.handle();
    glfwSetWindowUserPointer(w, &events_);
    glfwSetDropCallback(w, [](GLFWwindow* window, int count, const char** paths) {
        for (int i = 0; i < count; ++i) events_of<Events>(window).dropped.emplace_back(paths[i]);
    });
    glfwSetKeyCallback(w, [](GLFWwindow* window, int key, int, int action, int) {
        // Repeats are not transitions: Dear ImGui makes its own from how long a key is down.
        if (action != GLFW_REPEAT)
            events_of<Events>(window).input.push_key(key, action == GLFW_PRESS);
    });
    glfwSetMouseButtonCallback(w, [](GLFWwindow* window, int button, int action, int) {
        events_of<Events>(window).input.push_button(button, action == GLFW_PRESS);
    });
    glfwSetCursorPosCallback(w, [](GLFWwindow* window, double x, double y) {
        events_of<Events>(window).input.push_cursor(float(x), float(y));
    });
    glfwSetCursorEnterCallback(w, [](GLFWwindow* window, int entered) {
        events_of<Events>(window).input.push_cursor_inside(entered == GLFW_TRUE);
        ImGui_ImplGlfw_CursorEnterCallback(window, entered);
    });
    glfwSetCharCallback(w, ImGui_ImplGlfw_CharCallback);
    glfwSetScrollCallback(w, [](GLFWwindow* window, double x, double y) {
        events_of<Events>(window).input.push_wheel(float(y));
        ImGui::GetIO().MouseWheelH += float(x);  // no one reads it in order
    });
    glfwSetWindowFocusCallback(w, ImGui_ImplGlfw_WindowFocusCallback);
    glfwSetMonitorCallback(ImGui_ImplGlfw_MonitorCallback);
    double x = 0, y = 0;
    glfwGetCursorPos(w, &x, &y);
    input_.cursor = {float(x), float(y)};
    input_.cursor_inside = glfwGetWindowAttrib(w, GLFW_HOVERED) == GLFW_TRUE;
}

void TrainerWindow::replay_input() {
    events_.input.replay_frame(input_);
    ImGuiIO& io = ImGui::GetIO();
    for (int k = 0; k < InputState::kKeys; ++k) io.KeysDown[k] = input_.keys[k];
    for (int b = 0; b < InputState::kButtons; ++b) io.MouseDown[b] = input_.buttons[b];
    io.MousePos = input_.cursor_inside ? ImVec2(input_.cursor.x, input_.cursor.y)
                                       : ImVec2(-FLT_MAX, -FLT_MAX);
    const auto down = [&](int left, int right) { return input_.keys[left] || input_.keys[right]; };
    io.KeyCtrl = down(GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL);
    io.KeyShift = down(GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT);
    io.KeyAlt = down(GLFW_KEY_LEFT_ALT, GLFW_KEY_RIGHT_ALT);
    io.KeySuper = down(GLFW_KEY_LEFT_SUPER, GLFW_KEY_RIGHT_SUPER);
    io.MouseWheel += input_.wheel;
}

bool TrainerWindow::poll_events() {
    glfwPollEvents();
    return !glfwWindowShouldClose(glfw_.handle());
}

void TrainerWindow::request_close() {
    glfwSetWindowShouldClose(glfw_.handle(), GLFW_TRUE);
}

void TrainerWindow::set_title(const std::string& title) {
    glfwSetWindowTitle(glfw_.handle(), title.c_str());
}

void TrainerWindow::new_frame() {
    if (const float s = wanted_scale(); s != scale_) apply_scale(s, true);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();  // polls the cursor and buttons itself: replay_input overrides them
    replay_input();
    ImGui::NewFrame();
}

FramebufferSize TrainerWindow::render() {
    ImGui::Render();
    FramebufferSize size;
    glfwGetFramebufferSize(glfw_.handle(), &size.width, &size.height);
    glViewport(0, 0, size.width, size.height);
    glClearColor(0.08f, 0.08f, 0.09f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    return size;
}

void TrainerWindow::present() {
    glfwSwapBuffers(glfw_.handle());
}

std::vector<std::string> TrainerWindow::take_dropped() {
    return std::exchange(events_.dropped, {});
}

}  // namespace volpaint
