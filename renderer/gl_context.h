#pragma once
// Where the renderer draws: one rendering path, and only the creation of the context differs
// (OSMesa off-screen, GLFW in a window). Every GL call goes through gl().
#include <string>

#include "renderer/gl_functions.h"

namespace volpaint {

// Mouse input gathered since the last frame (windowed contexts only; off-screen gives zeros).
struct InputDelta {
    double drag_x = 0, drag_y = 0;  // pixels dragged with the left button held
    double scroll = 0;              // wheel clicks
    bool any() const { return drag_x != 0 || drag_y != 0 || scroll != 0; }
};

class GlContext {
  public:
    virtual ~GlContext() = default;
    virtual const GlFunctions& gl() const = 0;
    // GL calls go to the current context; a renderer makes its own current when it is made.
    virtual void make_current() = 0;
    virtual int width() const = 0;
    virtual int height() const = 0;
    // Shows the finished frame (swaps buffers in a window; finishes rendering off-screen).
    virtual void present() = 0;
    // Processes window events; false once the user closed the window.
    virtual bool poll_events() { return true; }
    virtual InputDelta take_input() { return {}; }
    virtual void set_title(const std::string&) {}
    // GL_VERSION and GL_RENDERER of the context, for logs.
    std::string describe() const;
};

}  // namespace volpaint
