#pragma once
// An RGB texture for ImGui::Image, owned RAII-style. Only GL 1.1 entry points, which libGL exports
// directly, so the trainer needs no GL loader of its own.
#include <GL/gl.h>

#include <cstdint>
#include <utility>

#include "trainer/engine/slice_image.h"

namespace volpaint {

class GlTexture {
  public:
    GlTexture() = default;
    ~GlTexture() { release(); }
    GlTexture(const GlTexture&) = delete;
    GlTexture& operator=(const GlTexture&) = delete;
    GlTexture(GlTexture&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    GlTexture& operator=(GlTexture&& other) noexcept {
        if (this != &other) {
            release();
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }

    void upload(const RgbImage& image) {
        if (!id_) glGenTextures(1, &id_);
        glBindTexture(GL_TEXTURE_2D, id_);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);  // voxels stay crisp
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, image.width, image.height, 0, GL_RGB,
                     GL_UNSIGNED_BYTE, image.rgb.data());
    }
    GLuint id() const { return id_; }

  private:
    void release() {
        if (id_) glDeleteTextures(1, &id_);
        id_ = 0;
    }
    GLuint id_ = 0;
};

}  // namespace volpaint
