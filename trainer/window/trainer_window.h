#pragma once
// The trainer's window: GLFW (renderer/glfw_window.h) with vertical sync, and Dear ImGui on it
// through its GLFW and OpenGL 3 backends. Each frame the app calls poll_events(), new_frame(),
// builds its UI, then render() and present(); trainer/window/trainer_app.h is that app.
//
// HiDPI: the UI is scaled by the monitor's content scale (glfwGetWindowContentScale: Xft.dpi on
// X11, the compositor's scale on Wayland) or by a fixed --ui-scale; the text is a TrueType font
// rasterised at that size (DejaVu Sans when installed), so it stays sharp instead of a 13-pixel
// bitmap font blown up. A window moved to a monitor of another scale is re-laid at the next frame.
//
// Input: keys, buttons and cursor moves are queued and replayed one transition a frame
// (trainer/window/input_queue.h), so nothing a person does is lost when frames are slow.
#include <string>
#include <vector>

#include "renderer/glfw_window.h"
#include "trainer/window/input_queue.h"

namespace volpaint {

struct FramebufferSize {
    int width = 0, height = 0;
};

class TrainerWindow {
  public:
    // `ui_scale` 0: the monitor's. Throws std::runtime_error with GLFW's reason when no window
    // can be opened.
    TrainerWindow(int width, int height, float ui_scale = 0);
    ~TrainerWindow();
    TrainerWindow(const TrainerWindow&) = delete;
    TrainerWindow& operator=(const TrainerWindow&) = delete;

    bool poll_events();  // false once the user closed the window
    void new_frame();
    // Draws the frame's Dear ImGui draw data over the background, not yet shown.
    FramebufferSize render();
    void present();
    void request_close();
    void set_title(const std::string& title);

    float ui_scale() const { return scale_; }
    // Paths dropped onto the window since the last call (glfwSetDropCallback), oldest first.
    std::vector<std::string> take_dropped();
    // Every cursor position of this frame in order (trainer/window/input_queue.h): a drag paints
    // through all of them, not only the last.
    const std::vector<CursorSample>& cursor_path() const { return input_.cursor_path; }

  private:
    float wanted_scale() const;
    // Fonts and style sizes; call between frames. The backend makes the first font texture
    // itself on its first frame, so only later changes rebuild it here.
    void apply_scale(float scale, bool rebuild_texture);
    void install_callbacks();
    // This frame's keys, buttons and cursor from the queue, over what the GLFW backend polled.
    void replay_input();

    GlfwWindow glfw_;  // outlives Dear ImGui, whose backends hold its window
    float fixed_scale_ = 0;
    float scale_ = 0;
    // What GLFW's callbacks collect between frames; the window's user pointer points here.
    struct Events {
        std::vector<std::string> dropped;
        InputQueue input;
    };
    Events events_;
    InputState input_;
};

}  // namespace volpaint
