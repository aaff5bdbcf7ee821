#include "renderer/gl_handle.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace volpaint {

void GlHandle::reset() {
    if (!id_ || !gl_) return;
    switch (kind_) {
        case GlKind::Texture:
            gl_->DeleteTextures(1, &id_);
            break;
        case GlKind::Program:
            gl_->DeleteProgram(id_);
            break;
        case GlKind::Framebuffer:
            gl_->DeleteFramebuffers(1, &id_);
            break;
        case GlKind::VertexArray:
            gl_->DeleteVertexArrays(1, &id_);
            break;
    }
    id_ = 0;
}

GlHandle make_texture(const GlFunctions& gl) {
    GLuint id = 0;
    gl.GenTextures(1, &id);
    return {gl, GlKind::Texture, id};
}

GlHandle make_framebuffer(const GlFunctions& gl) {
    GLuint id = 0;
    gl.GenFramebuffers(1, &id);
    return {gl, GlKind::Framebuffer, id};
}

GlHandle make_vertex_array(const GlFunctions& gl) {
    GLuint id = 0;
    gl.GenVertexArrays(1, &id);
    return {gl, GlKind::VertexArray, id};
}

namespace {
struct Shader {
    const GlFunctions& gl;
    GLuint id;
    ~Shader() { gl.DeleteShader(id); }
};

std::string shader_log(const GlFunctions& gl, GLuint id) {
    GLint length = 0;
    gl.GetShaderiv(id, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(std::size_t(std::max(length, 1)));
    gl.GetShaderInfoLog(id, length, nullptr, log.data());
    return log.data();
}

GLuint compile(const GlFunctions& gl, GLenum stage, const std::string& source) {
    const GLuint id = gl.CreateShader(stage);
    const char* text = source.c_str();
    gl.ShaderSource(id, 1, &text, nullptr);
    gl.CompileShader(id);
    GLint ok = 0;
    gl.GetShaderiv(id, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        const std::string log = shader_log(gl, id);
        gl.DeleteShader(id);
        throw std::runtime_error(std::string("GLSL ") +
                                 (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                                 " shader does not compile: " + log);
    }
    return id;
}
}  // namespace

GlHandle make_program(const GlFunctions& gl, const std::string& vertex,
                      const std::string& fragment) {
    const Shader vs{gl, compile(gl, GL_VERTEX_SHADER, vertex)};
    const Shader fs{gl, compile(gl, GL_FRAGMENT_SHADER, fragment)};
    GlHandle program(gl, GlKind::Program, gl.CreateProgram());
    gl.AttachShader(program.id(), vs.id);
    gl.AttachShader(program.id(), fs.id);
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
