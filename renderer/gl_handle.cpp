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

GlTexture make_texture(const GlFunctions& gl) {
    GLuint id = 0;
    gl.GenTextures(1, &id);
    return {gl, id};
}

GlBuffer make_buffer(const GlFunctions& gl) {
    GLuint id = 0;
    gl.GenBuffers(1, &id);
    return {gl, id};
}

GlVertexArray make_vertex_array(const GlFunctions& gl) {
    GLuint id = 0;
    gl.GenVertexArrays(1, &id);
    return {gl, id};
}

GlFramebuffer make_framebuffer(const GlFunctions& gl) {
    GLuint id = 0;
    gl.GenFramebuffers(1, &id);
    return {gl, id};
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
