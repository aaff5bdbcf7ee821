#include "trainer/trainer_window.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "renderer/gl_version.h"

namespace volpaint {

TrainerWindow::TrainerWindow(int width, int height)
    : glfw_({.width = width, .height = height, .title = "volpaint trainer", .swap_interval = 1}) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; no imgui.ini beside the data
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(glfw_.handle(), true);
    ImGui_ImplOpenGL3_Init(glsl_version_line().c_str());
}

TrainerWindow::~TrainerWindow() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

bool TrainerWindow::poll_events() {
    glfwPollEvents();
    return !glfwWindowShouldClose(glfw_.handle());
}

void TrainerWindow::new_frame() {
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

}  // namespace volpaint
