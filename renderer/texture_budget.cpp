#include "renderer/texture_budget.h"

#include <cstdio>

namespace volpaint {

namespace {
// GL_NVX_gpu_memory_info's dedicated memory in KiB; not in Mesa's headers.
constexpr GLenum kDedicatedVideoMemoryNvx = 0x9047;

std::optional<std::size_t> reported_dedicated_memory(const GlFunctions& gl) {
    while (gl.GetError() != GL_NO_ERROR) {
    }
    GLint kib = 0;
    gl.GetIntegerv(kDedicatedVideoMemoryNvx, &kib);
    // Without the extension the query is an invalid enum: clear it, so no later check sees it.
    if (gl.GetError() != GL_NO_ERROR || kib <= 0) return std::nullopt;
    return std::size_t(kib) << 10;
}
}  // namespace

std::string mebibytes(std::size_t bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.0f MiB", double(bytes) / double(1 << 20));
    return text;
}

TextureBudget texture_budget_of(const GlFunctions& gl, std::optional<double> flag_mib) {
    if (flag_mib) return {std::size_t(*flag_mib * double(1 << 20)), "--texture-budget"};
    if (const auto dedicated = reported_dedicated_memory(gl))
        return {*dedicated / 4 * 3, "3/4 of the " + mebibytes(*dedicated) + " the GPU reports"};
    return {kDefaultTextureBudget, "default: the driver reports no texture memory"};
}

}  // namespace volpaint
