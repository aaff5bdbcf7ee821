#pragma once
// Text over the image, drawn with stb_easy_font's quads through a tiny shader of its own: the
// status line (fps, weight version, connection state) and panels of lines (help, waiting).
#include <string>
#include <vector>

#include "renderer/gl_handle.h"

namespace volpaint {

enum class PanelPlace { Centre, BelowStatus };

class TextOverlay {
  public:
    // The uniforms shaders/overlay.*.glsl declare, which the overlay looks up.
    static constexpr const char* kViewportUniform = "uViewport";
    static constexpr const char* kColourUniform = "uTextColour";

    explicit TextOverlay(const GlFunctions& gl);

    // Draws `line` at the top left of a width x height framebuffer, on a dark band.
    void draw(const std::string& line, int width, int height);
    // Draws `lines` on a dark box, centred or at the left under the status line. A tab in a line
    // starts a second column, aligned across the lines (stb_easy_font's glyphs are proportional).
    void draw_panel(const std::vector<std::string>& lines, int width, int height, PanelPlace place);

  private:
    void begin(int width, int height) const;
    void end(const char* where) const;
    void draw_triangles(const std::vector<float>& xy, float r, float g, float b, float a) const;

    const GlFunctions& gl_;
    GlProgram program_;
    GLint viewport_ = -1, colour_ = -1;  // uniform locations, looked up once
    GlVertexArray vertex_array_;
    GlBuffer buffer_;
};

}  // namespace volpaint
