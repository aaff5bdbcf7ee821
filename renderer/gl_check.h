#pragma once
// glGetError checks at the points where GL work is complete (scene set-up, each frame). Debug
// builds make them; release builds skip them, because on a real driver glGetError waits for the
// command queue.
#include <string>
#include <string_view>

#include "renderer/gl_functions.h"

namespace volpaint {

#ifdef NDEBUG
inline constexpr bool kGlErrorChecks = false;
#else
inline constexpr bool kGlErrorChecks = true;
#endif

// "GL_INVALID_OPERATION", or the number for a code the table does not know.
std::string gl_error_name(GLenum error);

// The name of an error code no table knows, for GL and EGL alike: "GL error 0x50a".
std::string unnamed_error(std::string_view api, long long code);

// Takes every pending error; throws std::runtime_error "GL error GL_INVALID_ENUM after <where>"
// naming all of them when there was one.
void throw_on_gl_error(const GlFunctions& gl, std::string_view where);

inline void debug_check_gl(const GlFunctions& gl, std::string_view where) {
    if constexpr (kGlErrorChecks) throw_on_gl_error(gl, where);
}

}  // namespace volpaint
