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

class EglContext final : public SizedGlContext {
  public:
    // Tries each EGL device (hardware first), then the surfaceless platform. Throws
    // std::runtime_error starting "EGL:" and giving each platform's reason when none works.
    EglContext(int width, int height, EglPlatform platform = EglPlatform::Any);
    ~EglContext() override;

    void make_current() override;
    void present() override;
    std::string platform() const override;

    struct Handle;  // EGL display, context and surface

  private:
    std::unique_ptr<Handle> handle_;
};

}  // namespace volpaint
