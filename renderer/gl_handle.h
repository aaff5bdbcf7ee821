#pragma once
// Typed owners of GL object names: each deletes its object with the function table of the context
// that made it, and a texture cannot be passed where a buffer or a program is wanted.
#include <string>
#include <utility>

#include "renderer/gl_functions.h"

namespace volpaint {

enum class GlKind { Texture, Buffer, VertexArray, Framebuffer, Shader, Program };

void delete_gl_object(const GlFunctions& gl, GlKind kind, GLuint id);

template <GlKind Kind>
class GlObject {
  public:
    GlObject() = default;
    GlObject(const GlFunctions& gl, GLuint id) : gl_(&gl), id_(id) {}
    ~GlObject() { reset(); }
    GlObject(GlObject&& o) noexcept : gl_(o.gl_), id_(std::exchange(o.id_, 0)) {}
    GlObject& operator=(GlObject&& o) noexcept {
        if (this != &o) {
            reset();
            gl_ = o.gl_;
            id_ = std::exchange(o.id_, 0);
        }
        return *this;
    }
    GlObject(const GlObject&) = delete;
    GlObject& operator=(const GlObject&) = delete;

    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset() {
        if (id_ && gl_) delete_gl_object(*gl_, Kind, id_);
        id_ = 0;
    }

  private:
    const GlFunctions* gl_ = nullptr;
    GLuint id_ = 0;
};

using GlTexture = GlObject<GlKind::Texture>;
using GlBuffer = GlObject<GlKind::Buffer>;
using GlVertexArray = GlObject<GlKind::VertexArray>;
using GlFramebuffer = GlObject<GlKind::Framebuffer>;
using GlShader = GlObject<GlKind::Shader>;
using GlProgram = GlObject<GlKind::Program>;

GlTexture make_texture(const GlFunctions& gl);
GlBuffer make_buffer(const GlFunctions& gl);
GlVertexArray make_vertex_array(const GlFunctions& gl);
GlFramebuffer make_framebuffer(const GlFunctions& gl);
// Compiles and links; throws std::runtime_error with the compiler's log and the stage.
GlProgram make_program(const GlFunctions& gl, const std::string& vertex,
                       const std::string& fragment);

}  // namespace volpaint
