#pragma once
// One line of text over the image (fps, weight version, connection state), drawn with
// stb_easy_font's quads through a tiny shader of its own.
#include <string>

#include "renderer/gl_handle.h"

namespace volpaint {

class TextOverlay {
  public:
    explicit TextOverlay(const GlFunctions& gl);
    ~TextOverlay();
    TextOverlay(const TextOverlay&) = delete;
    TextOverlay& operator=(const TextOverlay&) = delete;

    // Draws `line` at the top left of a width x height framebuffer, on a dark band.
    void draw(const std::string& line, int width, int height);

  private:
    const GlFunctions& gl_;
    GlHandle program_;
    GlHandle vertex_array_;
    GLuint buffer_ = 0;
};

}  // namespace volpaint
