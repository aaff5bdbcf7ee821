#include "renderer/gl_check.h"

#include <sstream>
#include <stdexcept>

namespace volpaint {

std::string gl_error_name(GLenum error) {
    switch (error) {
        case GL_NO_ERROR:
            return "GL_NO_ERROR";
        case GL_INVALID_ENUM:
            return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE:
            return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION:
            return "GL_INVALID_OPERATION";
        case GL_INVALID_FRAMEBUFFER_OPERATION:
            return "GL_INVALID_FRAMEBUFFER_OPERATION";
        case GL_OUT_OF_MEMORY:
            return "GL_OUT_OF_MEMORY";
        case GL_STACK_UNDERFLOW:
            return "GL_STACK_UNDERFLOW";
        case GL_STACK_OVERFLOW:
            return "GL_STACK_OVERFLOW";
        default:
            return unnamed_error("GL", error);
    }
}

std::string unnamed_error(std::string_view api, long long code) {
    std::ostringstream s;
    s << api << " error 0x" << std::hex << code;
    return s.str();
}

void throw_on_gl_error(const GlFunctions& gl, std::string_view where) {
    // GL keeps one flag per error kind, so a handful of calls drains the queue; the bound keeps a
    // lost context (which may report forever) from hanging here.
    constexpr int kMaxErrors = 8;
    std::ostringstream message;
    message << "GL error ";
    int count = 0;
    for (GLenum e = gl.GetError(); e != GL_NO_ERROR && count < kMaxErrors; e = gl.GetError())
        message << (count++ ? ", " : "") << gl_error_name(e);
    message << " after " << where;
    if (count > 0) throw std::runtime_error(message.str());
}

}  // namespace volpaint
