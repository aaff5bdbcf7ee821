#pragma once
// One line of text over the image (fps, weight version, connection state), drawn with
// stb_easy_font's quads through a tiny shader of its own.
#include <string>
#include <vector>

#include "renderer/gl_handle.h"

namespace volpaint {

class TextOverlay {
  public:
    explicit TextOverlay(const GlFunctions& gl);

    // Draws `line` at the top left of a width x height framebuffer, on a dark band.
    void draw(const std::string& line, int width, int height);

  private:
    void draw_triangles(const std::vector<float>& xy, float r, float g, float b, float a) const;

    const GlFunctions& gl_;
    GlProgram program_;
    GLint viewport_ = -1, colour_ = -1;  // uniform locations, looked up once
    GlVertexArray vertex_array_;
    GlBuffer buffer_;
};

}  // namespace volpaint
