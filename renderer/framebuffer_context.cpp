#include "renderer/framebuffer_context.h"

#include <stdexcept>
#include <string>

namespace volpaint {

FramebufferContext::FramebufferContext(GlFunctions gl, int width, int height)
    : SizedGlContext(gl), colour_(make_texture(gl_)), framebuffer_(make_framebuffer(gl_)) {
    resize(width, height);
}

void FramebufferContext::resize(int width, int height) {
    if (width < 1 || height < 1)
        throw std::invalid_argument("framebuffer: size " + std::to_string(width) + " x " +
                                    std::to_string(height) + " (at least 1 x 1)");
    if (width == width_ && height == height_) return;
    gl_.BindTexture(GL_TEXTURE_2D, colour_.id());
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                   nullptr);
    GLint previous = 0;  // the host's binding stays as it was
    gl_.GetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour_.id(), 0);
    const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("framebuffer: " + std::to_string(width) + " x " +
                                 std::to_string(height) + " RGBA8 is incomplete (status " +
                                 std::to_string(status) + ")");
    width_ = width;
    height_ = height;
}

void FramebufferContext::present() {
    gl_.Finish();
}

}  // namespace volpaint
