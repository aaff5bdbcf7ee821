#pragma once
// Where the renderer draws: one rendering path, and only the creation of the context differs
// (OSMesa or EGL off-screen, GLFW in a window). Every GL call goes through gl().
#include <string>

#include "renderer/gl_functions.h"
#include "renderer/view_input.h"

namespace volpaint {

class GlContext {
  public:
    GlContext() = default;
    virtual ~GlContext() = default;
    // A context owns a driver's state, and the renderer holds on to the one it was made with.
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;
    virtual const GlFunctions& gl() const = 0;
    // GL calls go to the current context; a renderer makes its own current when it is made.
    virtual void make_current() = 0;
    virtual int width() const = 0;
    virtual int height() const = 0;
    // The framebuffer object frames are drawn into: 0, the context's own (a window's back buffer
    // or an off-screen surface), unless the context is a framebuffer object inside another's.
    virtual GLuint framebuffer() const { return 0; }
    // Shows the finished frame (swaps buffers in a window; finishes rendering off-screen).
    virtual void present() = 0;
    // Processes window events; false once the user closed the window.
    virtual bool poll_events() { return true; }
    // Mouse and keys since the last call (windowed contexts only; off-screen gives nothing).
    virtual InputDelta take_input() { return {}; }
    virtual void set_title(const std::string&) {}
    // No window: nobody closes it, so runs end after their frames and wait for a first scene.
    virtual bool offscreen() const { return true; }
    // Which window system or EGL platform made the context, for logs ("" when nothing to add).
    virtual std::string platform() const { return {}; }
    // GL_VERSION and GL_RENDERER of the context (and its platform), for logs.
    std::string describe() const;
};

// A context that keeps its entry points and size itself: the off-screen ones and a framebuffer
// object inside another context (a window's size is whatever GLFW says).
class SizedGlContext : public GlContext {
  public:
    const GlFunctions& gl() const override { return gl_; }
    int width() const override { return width_; }
    int height() const override { return height_; }

  protected:
    SizedGlContext() = default;
    explicit SizedGlContext(GlFunctions gl) : gl_(gl) {}

    GlFunctions gl_;
    int width_ = 0, height_ = 0;
};

}  // namespace volpaint
