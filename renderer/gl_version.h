#pragma once
// The one OpenGL version the renderer is written against: every context asks for it and every
// shader's #version line says it. 3.3 core has all the renderer uses (3-D textures, unsigned
// integer uniforms, gl_VertexID, float render targets); llvmpipe gives 4.5 when asked for 3.3,
// which is fine, since a context may exceed the floor but never fall below it.
#include <string>

namespace volpaint {

struct GlVersion {
    int major;
    int minor;
};

inline constexpr GlVersion kGlVersion{3, 3};
inline constexpr int kGlslVersion = kGlVersion.major * 100 + kGlVersion.minor * 10;

// "#version 330 core"
inline std::string glsl_version_line() {
    return std::string("#version ").append(std::to_string(kGlslVersion)).append(" core");
}

// "3.3"
inline std::string gl_version_text() {
    return std::to_string(kGlVersion.major).append(".").append(std::to_string(kGlVersion.minor));
}

}  // namespace volpaint
