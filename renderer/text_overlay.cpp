#include "renderer/text_overlay.h"

#include <vector>

#include <stb/stb_easy_font.h>

#include "embedded_shaders.h"  // generated from renderer/shaders/*.glsl
#include "renderer/gl_check.h"
#include "renderer/shader_composer.h"
#include "renderer/shader_uniforms.h"

namespace volpaint {

namespace {
constexpr float kScale = 2.0f;  // stb_easy_font draws ~7 px tall glyphs

// stb_easy_font quads (x, y, z, rgba per vertex) as two triangles each, scaled and offset.
std::vector<float> text_triangles(const std::string& line, float x0, float y0) {
    std::vector<char> text(line.begin(), line.end());
    text.push_back('\0');
    std::vector<char> quads(64 * 1024);
    const int n = stb_easy_font_print(0, 0, text.data(), nullptr, quads.data(), int(quads.size()));
    std::vector<float> out;
    const auto vertex = [&](int q, int k) {
        const float* v = reinterpret_cast<const float*>(quads.data() + (q * 4 + k) * 16);
        out.push_back(x0 + kScale * v[0]);
        out.push_back(y0 + kScale * v[1]);
    };
    for (int q = 0; q < n; ++q)
        for (int k : {0, 1, 2, 0, 2, 3}) vertex(q, k);
    return out;
}

std::vector<float> band(float width, float height) {
    return {0, 0, width, 0, width, height, 0, 0, width, height, 0, height};
}
}  // namespace

TextOverlay::TextOverlay(const GlFunctions& gl)
    : gl_(gl),
      program_(make_program(gl, compose_shader(shaders::kOverlayVert, {}),
                            compose_shader(shaders::kOverlayFrag, {}))),
      viewport_(gl.GetUniformLocation(program_.id(), uniform::kViewport)),
      colour_(gl.GetUniformLocation(program_.id(), uniform::kTextColour)),
      vertex_array_(make_vertex_array(gl)),
      buffer_(make_buffer(gl)) {}

void TextOverlay::draw_triangles(const std::vector<float>& xy, float r, float g, float b,
                                 float a) const {
    gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(xy.size() * sizeof(float)), xy.data(),
                   GL_STREAM_DRAW);
    gl_.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    gl_.Uniform4f(colour_, r, g, b, a);
    gl_.DrawArrays(GL_TRIANGLES, 0, GLsizei(xy.size() / 2));
}

void TextOverlay::draw(const std::string& line, int width, int height) {
    gl_.UseProgram(program_.id());
    gl_.Uniform2f(viewport_, float(width), float(height));
    gl_.BindVertexArray(vertex_array_.id());
    gl_.BindBuffer(GL_ARRAY_BUFFER, buffer_.id());
    gl_.EnableVertexAttribArray(0);
    gl_.Enable(GL_BLEND);
    gl_.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    draw_triangles(band(float(width), 8 + 10 * kScale), 0, 0, 0, 0.6f);
    draw_triangles(text_triangles(line, 6, 6), 1, 1, 1, 1);
    gl_.Disable(GL_BLEND);
    debug_check_gl(gl_, "TextOverlay::draw");
}

}  // namespace volpaint
