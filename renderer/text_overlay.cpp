#include "renderer/text_overlay.h"

#include <vector>

#include <stb/stb_easy_font.h>

namespace volpaint {

namespace {
constexpr float kScale = 2.0f;  // stb_easy_font draws ~7 px tall glyphs

const char* kVertex = R"(#version 330 core
layout(location = 0) in vec2 pixel;
uniform vec2 uViewport;
void main() {
    vec2 ndc = pixel / uViewport * 2.0 - 1.0;
    gl_Position = vec4(ndc.x, -ndc.y, 0.0, 1.0);  // text coordinates grow downwards
}
)";

const char* kFragment = R"(#version 330 core
uniform vec4 uColour;
out vec4 outColour;
void main() { outColour = uColour; }
)";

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
      program_(make_program(gl, kVertex, kFragment)),
      vertex_array_(make_vertex_array(gl)) {
    gl_.GenBuffers(1, &buffer_);
}

TextOverlay::~TextOverlay() {
    gl_.DeleteBuffers(1, &buffer_);
}

void TextOverlay::draw(const std::string& line, int width, int height) {
    const GLuint p = program_.id();
    gl_.UseProgram(p);
    gl_.Uniform2f(gl_.GetUniformLocation(p, "uViewport"), float(width), float(height));
    gl_.BindVertexArray(vertex_array_.id());
    gl_.BindBuffer(GL_ARRAY_BUFFER, buffer_);
    gl_.EnableVertexAttribArray(0);
    const auto draw_triangles = [&](const std::vector<float>& xy, float r, float g, float b,
                                    float a) {
        gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(xy.size() * sizeof(float)), xy.data(),
                       GL_STREAM_DRAW);
        gl_.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
        gl_.Uniform4f(gl_.GetUniformLocation(p, "uColour"), r, g, b, a);
        gl_.DrawArrays(GL_TRIANGLES, 0, GLsizei(xy.size() / 2));
    };
    gl_.Enable(GL_BLEND);
    gl_.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    draw_triangles(band(float(width), 8 + 10 * kScale), 0, 0, 0, 0.6f);
    draw_triangles(text_triangles(line, 6, 6), 1, 1, 1, 1);
    gl_.Disable(GL_BLEND);
}

}  // namespace volpaint
