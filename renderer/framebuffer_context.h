#pragma once
// A GlContext that is a framebuffer object with a colour texture inside a context someone else
// made and keeps current (the trainer's window, where Dear ImGui shows the texture): the renderer
// draws into the texture instead of a window or an off-screen surface of its own.
#include "renderer/gl_context.h"
#include "renderer/gl_handle.h"

namespace volpaint {

class FramebufferContext final : public SizedGlContext {
  public:
    // `gl`: the host context's entry points. Throws std::runtime_error when the driver cannot
    // make an RGBA8 framebuffer of that size, std::invalid_argument for a size below 1 x 1.
    FramebufferContext(GlFunctions gl, int width, int height);

    void make_current() override {}  // the host's context is current: it owns the window
    void present() override;  // waits for the frame (nothing is shown here: the host shows it)
    GLuint framebuffer() const override { return framebuffer_.id(); }

    // The colour texture the frames land in, rows bottom-up as GL's.
    GLuint colour_texture() const { return colour_.id(); }
    // A new size reallocates the texture (its contents are undefined until the next frame).
    void resize(int width, int height);

  private:
    GlTexture colour_;
    GlFramebuffer framebuffer_;
};

}  // namespace volpaint
