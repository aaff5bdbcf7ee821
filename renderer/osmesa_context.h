#pragma once
// An off-screen OpenGL core context from OSMesa (llvmpipe) of at least the renderer's version
// (gl_version.h): for tests, benchmarks and machines without a display. Its colour buffer is host
// memory, rows bottom-up.
#include <cstdint>
#include <memory>
#include <vector>

#include "renderer/gl_context.h"

namespace volpaint {

class OsMesaContext final : public SizedGlContext {
  public:
    // Throws std::runtime_error when OSMesa cannot create a core-profile context.
    OsMesaContext(int width, int height);
    ~OsMesaContext() override;

    void make_current() override;
    void present() override;
    void resize(int width, int height);

  private:
    struct Handle;
    std::unique_ptr<Handle> handle_;
    std::vector<std::uint8_t> colour_;
};

}  // namespace volpaint
