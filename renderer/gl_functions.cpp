#include "renderer/gl_functions.h"

#include <stdexcept>
#include <string>

namespace volpaint {

GlFunctions load_gl_functions(const GlProcLoader& loader) {
    GlFunctions gl;
#define VOLPAINT_GL_LOAD(type, name)                      \
    gl.name = reinterpret_cast<type>(loader("gl" #name)); \
    if (!gl.name)                                         \
        throw std::runtime_error(std::string("OpenGL context lacks the function gl") + #name);
    VOLPAINT_GL_FUNCTIONS(VOLPAINT_GL_LOAD)
#undef VOLPAINT_GL_LOAD
    return gl;
}

}  // namespace volpaint
