#include "trainer/trainer_window.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>

#include "renderer/gl_version.h"

namespace volpaint {

namespace {

// Debian's fonts-dejavu-core; without it, Dear ImGui's own bitmap font, scaled.
constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr float kFontPixels = 15;  // at scale 1: about the size of the desktop's UI text

void on_drop(GLFWwindow* window, int count, const char** paths) {
    auto* dropped = static_cast<std::vector<std::string>*>(glfwGetWindowUserPointer(window));
    for (int i = 0; i < count; ++i) dropped->emplace_back(paths[i]);
}

}  // namespace

TrainerWindow::TrainerWindow(int width, int height, float ui_scale)
    : glfw_({.width = width, .height = height, .title = "volpaint trainer", .swap_interval = 1}),
      fixed_scale_(ui_scale) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; no imgui.ini beside the data
    ImGui_ImplGlfw_InitForOpenGL(glfw_.handle(), true);
    ImGui_ImplOpenGL3_Init(glsl_version_line().c_str());
    glfwSetWindowUserPointer(glfw_.handle(), &dropped_);
    glfwSetDropCallback(glfw_.handle(), on_drop);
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
    ImGui_ImplGlfw_NewFrame();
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
    return std::exchange(dropped_, {});
}

}  // namespace volpaint
