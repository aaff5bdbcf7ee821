#pragma once
// The trainer's window: GLFW (renderer/glfw_window.h) with vertical sync, and Dear ImGui on it
// through its GLFW and OpenGL 3 backends. Each frame the app calls poll_events(), new_frame(),
// builds its UI, then render() and present(); trainer/trainer_app.h is that app.
#include "renderer/glfw_window.h"

namespace volpaint {

struct FramebufferSize {
    int width = 0, height = 0;
};

class TrainerWindow {
  public:
    // Throws std::runtime_error with GLFW's reason when no window can be opened.
    TrainerWindow(int width, int height);
    ~TrainerWindow();
    TrainerWindow(const TrainerWindow&) = delete;
    TrainerWindow& operator=(const TrainerWindow&) = delete;

    bool poll_events();  // false once the user closed the window
    void new_frame();
    // Draws the frame's Dear ImGui draw data over the background, not yet shown.
    FramebufferSize render();
    void present();

  private:
    GlfwWindow glfw_;  // outlives Dear ImGui, whose backends hold its window
};

}  // namespace volpaint
