#pragma once
// A window with an OpenGL 3.3+ core context from GLFW. Its mouse and key events become
// InputDelta (view_input.h); what they do to the view is view_controls.h's.
#include <memory>
#include <optional>
#include <string>

#include "renderer/gl_context.h"

namespace volpaint {

// The keys that type no character (Esc, F1), by GLFW key code.
std::optional<ViewKey> view_key_for_glfw_key(int key);

class GlfwContext final : public GlContext {
  public:
    // Throws std::runtime_error when GLFW has no display or cannot create the context.
    GlfwContext(int width, int height, const std::string& title);
    ~GlfwContext() override;

    const GlFunctions& gl() const override { return gl_; }
    void make_current() override;
    int width() const override;
    int height() const override;
    void present() override;
    bool poll_events() override;
    InputDelta take_input() override;
    void set_title(const std::string& title) override;
    bool offscreen() const override { return false; }

    struct Window;  // GLFW state and its callbacks' accumulated input

  private:
    std::unique_ptr<Window> window_;
    GlFunctions gl_;
};

}  // namespace volpaint
