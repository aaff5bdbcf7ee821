#pragma once
// Owns one GL object name (texture, program, framebuffer, vertex array) and deletes it with the
// function table of the context that made it.
#include <string>
#include <utility>

#include "renderer/gl_functions.h"

namespace volpaint {

enum class GlKind { Texture, Program, Framebuffer, VertexArray };

class GlHandle {
  public:
    GlHandle() = default;
    GlHandle(const GlFunctions& gl, GlKind kind, GLuint id) : gl_(&gl), kind_(kind), id_(id) {}
    ~GlHandle() { reset(); }
    GlHandle(GlHandle&& o) noexcept : gl_(o.gl_), kind_(o.kind_), id_(std::exchange(o.id_, 0)) {}
    GlHandle& operator=(GlHandle&& o) noexcept {
        if (this != &o) {
            reset();
            gl_ = o.gl_;
            kind_ = o.kind_;
            id_ = std::exchange(o.id_, 0);
        }
        return *this;
    }
    GlHandle(const GlHandle&) = delete;
    GlHandle& operator=(const GlHandle&) = delete;

    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset();

  private:
    const GlFunctions* gl_ = nullptr;
    GlKind kind_ = GlKind::Texture;
    GLuint id_ = 0;
};

GlHandle make_texture(const GlFunctions& gl);
GlHandle make_framebuffer(const GlFunctions& gl);
GlHandle make_vertex_array(const GlFunctions& gl);
// Compiles and links; throws std::runtime_error with the compiler's log and the stage.
GlHandle make_program(const GlFunctions& gl, const std::string& vertex,
                      const std::string& fragment);

}  // namespace volpaint
