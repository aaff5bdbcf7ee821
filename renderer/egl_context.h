#pragma once
// An off-screen OpenGL core context from EGL, for render machines without an X server: GPU
// nodes through the device platform (EGL_EXT_device_enumeration), Mesa's surfaceless platform
// (llvmpipe) otherwise. This file pair is the only place that includes EGL.
#include <memory>
#include <string>

#include "renderer/gl_context.h"

namespace volpaint {

// Which EGL platforms to try; Any is the device platform, then surfaceless (tests pick one).
enum class EglPlatform { Any, Device, Surfaceless };

class EglContext final : public GlContext {
  public:
    // Tries each EGL device (hardware first), then the surfaceless platform. Throws
    // std::runtime_error starting "EGL:" and giving each platform's reason when none works.
    EglContext(int width, int height, EglPlatform platform = EglPlatform::Any);
    ~EglContext() override;
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    const GlFunctions& gl() const override { return gl_; }
    void make_current() override;
    int width() const override { return width_; }
    int height() const override { return height_; }
    void present() override;
    bool offscreen() const override { return true; }
    std::string platform() const override;

    struct Handle;  // EGL display, context and surface

  private:
    std::unique_ptr<Handle> handle_;
    int width_ = 0, height_ = 0;
    GlFunctions gl_;
};

}  // namespace volpaint
