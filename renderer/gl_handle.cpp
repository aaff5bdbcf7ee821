#include "renderer/gl_handle.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace volpaint {

void delete_gl_object(const GlFunctions& gl, GlKind kind, GLuint id) {
    switch (kind) {
        case GlKind::Texture:
            gl.DeleteTextures(1, &id);
            break;
        case GlKind::Buffer:
            gl.DeleteBuffers(1, &id);
            break;
        case GlKind::VertexArray:
            gl.DeleteVertexArrays(1, &id);
            break;
        case GlKind::Framebuffer:
            gl.DeleteFramebuffers(1, &id);
            break;
        case GlKind::Shader:
            gl.DeleteShader(id);
            break;
        case GlKind::Program:
            gl.DeleteProgram(id);
            break;
    }
}

namespace {
// One object from a glGen* entry point of the context's table (they share one signature),
// owned by its typed handle.
template <class Handle>
Handle generate(const GlFunctions& gl, PFNGLGENTEXTURESPROC GlFunctions::*gen) {
    GLuint id = 0;
    (gl.*gen)(1, &id);
    return {gl, id};
}
}  // namespace

GlTexture make_texture(const GlFunctions& gl) {
    return generate<GlTexture>(gl, &GlFunctions::GenTextures);
}

GlBuffer make_buffer(const GlFunctions& gl) {
    return generate<GlBuffer>(gl, &GlFunctions::GenBuffers);
}

GlVertexArray make_vertex_array(const GlFunctions& gl) {
    return generate<GlVertexArray>(gl, &GlFunctions::GenVertexArrays);
}

GlFramebuffer make_framebuffer(const GlFunctions& gl) {
    return generate<GlFramebuffer>(gl, &GlFunctions::GenFramebuffers);
}

namespace {
std::string shader_log(const GlFunctions& gl, GLuint id) {
    GLint length = 0;
    gl.GetShaderiv(id, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(std::size_t(std::max(length, 1)));
    gl.GetShaderInfoLog(id, length, nullptr, log.data());
    return log.data();
}

GlShader compile(const GlFunctions& gl, GLenum stage, const std::string& source) {
    GlShader shader(gl, gl.CreateShader(stage));
    const char* text = source.c_str();
    gl.ShaderSource(shader.id(), 1, &text, nullptr);
    gl.CompileShader(shader.id());
    GLint ok = 0;
    gl.GetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    if (!ok)
        throw std::runtime_error(std::string("GLSL ") +
                                 (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                                 " shader does not compile: " + shader_log(gl, shader.id()));
    return shader;
}
}  // namespace

GlProgram make_program(const GlFunctions& gl, const std::string& vertex,
                       const std::string& fragment) {
    // The shaders are flagged for deletion when they go out of scope; the program keeps them.
    const GlShader vs = compile(gl, GL_VERTEX_SHADER, vertex);
    const GlShader fs = compile(gl, GL_FRAGMENT_SHADER, fragment);
    GlProgram program(gl, gl.CreateProgram());
    gl.AttachShader(program.id(), vs.id());
    gl.AttachShader(program.id(), fs.id());
    gl.LinkProgram(program.id());
    GLint ok = 0;
    gl.GetProgramiv(program.id(), GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        gl.GetProgramiv(program.id(), GL_INFO_LOG_LENGTH, &length);
        std::vector<char> log(std::size_t(std::max(length, 1)));
        gl.GetProgramInfoLog(program.id(), length, nullptr, log.data());
        throw std::runtime_error(std::string("GLSL program does not link: ") + log.data());
    }
    return program;
}

}  // namespace volpaint
