#pragma once
// An off-screen OpenGL core context from OSMesa (llvmpipe) of at least the renderer's version
// (gl_version.h): for tests, benchmarks and machines without a display. Its colour buffer is host
// memory, rows bottom-up.
#include <cstdint>
#include <memory>
#include <vector>

#include "renderer/gl_context.h"

namespace volpaint {

class OsMesaContext final : public GlContext {
  public:
    // Throws std::runtime_error when OSMesa cannot create a core-profile context.
    OsMesaContext(int width, int height);
    ~OsMesaContext() override;
    OsMesaContext(const OsMesaContext&) = delete;
    OsMesaContext& operator=(const OsMesaContext&) = delete;

    const GlFunctions& gl() const override { return gl_; }
    void make_current() override;
    int width() const override { return width_; }
    int height() const override { return height_; }
    void present() override;
    bool offscreen() const override { return true; }
    void resize(int width, int height);

  private:
    struct Handle;
    std::unique_ptr<Handle> handle_;
    int width_ = 0, height_ = 0;
    std::vector<std::uint8_t> colour_;
    GlFunctions gl_;
};

}  // namespace volpaint
