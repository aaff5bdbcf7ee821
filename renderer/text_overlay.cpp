#include "renderer/text_overlay.h"

#include <algorithm>
#include <sstream>
#include <vector>

#include <stb/stb_easy_font.h>

#include "embedded_shaders.h"  // generated from renderer/shaders/*.glsl
#include "renderer/gl_check.h"
#include "renderer/shader_composer.h"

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

constexpr float kLineHeight = 12 * kScale;  // stb_easy_font's own line advance
constexpr float kStatusBand = 8 + 10 * kScale;
constexpr float kPadding = 10;

std::vector<float> rectangle(float x, float y, float width, float height) {
    return {x, y, x + width, y, x + width, y + height, x, y, x + width, y + height, x, y + height};
}

float text_width(const std::string& line) {
    std::vector<char> text(line.begin(), line.end());
    text.push_back('\0');
    return kScale * float(stb_easy_font_width(text.data()));
}
// Splits a line between words until each piece fits `max_width` pixels (a word longer than that
// stays whole); continuation lines are indented.
std::vector<std::string> wrap(const std::string& line, float max_width) {
    std::vector<std::string> out{""};
    std::istringstream words(line);
    for (std::string word; words >> word;) {
        const std::string longer = out.back().empty() ? word : out.back() + " " + word;
        if (text_width(longer) <= max_width ||
            out.back().find_first_not_of(' ') == std::string::npos)
            out.back() = longer;
        else
            out.push_back("  " + word);
    }
    return out;
}

// Lines without columns are wrapped to the window; a status reason can be long.
std::vector<std::string> wrap_all(const std::vector<std::string>& lines, float max_width) {
    std::vector<std::string> out;
    for (const auto& line : lines) {
        if (line.find('\t') != std::string::npos) {
            out.push_back(line);
            continue;
        }
        for (auto& piece : wrap(line, max_width)) out.push_back(std::move(piece));
    }
    return out;
}

struct PanelColumns {
    std::vector<std::string> first, second;
    float second_x = 0;  // where the second column starts, from the text's left edge
    float width = 0;     // of the widest line
};

PanelColumns split_columns(const std::vector<std::string>& lines) {
    PanelColumns c;
    for (const auto& line : lines) {
        const auto tab = line.find('\t');
        c.first.push_back(line.substr(0, tab));
        c.second.push_back(tab == std::string::npos ? "" : line.substr(tab + 1));
        if (tab != std::string::npos)
            c.second_x = std::max(c.second_x, text_width(c.first.back()) + 4 * kScale);
    }
    for (std::size_t i = 0; i < lines.size(); ++i)
        c.width = std::max(c.width, c.second[i].empty() ? text_width(c.first[i])
                                                        : c.second_x + text_width(c.second[i]));
    return c;
}
}  // namespace

TextOverlay::TextOverlay(const GlFunctions& gl)
    : gl_(gl),
      program_(make_program(gl, compose_shader(shaders::kOverlayVert, {}),
                            compose_shader(shaders::kOverlayFrag, {}))),
      viewport_(gl.GetUniformLocation(program_.id(), kViewportUniform)),
      colour_(gl.GetUniformLocation(program_.id(), kColourUniform)),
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

void TextOverlay::begin(int width, int height) const {
    gl_.UseProgram(program_.id());
    gl_.Uniform2f(viewport_, float(width), float(height));
    gl_.BindVertexArray(vertex_array_.id());
    gl_.BindBuffer(GL_ARRAY_BUFFER, buffer_.id());
    gl_.EnableVertexAttribArray(0);
    gl_.Enable(GL_BLEND);
    gl_.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

void TextOverlay::end(const char* where) const {
    gl_.Disable(GL_BLEND);
    debug_check_gl(gl_, where);
}

void TextOverlay::draw(const std::string& line, int width, int height) {
    begin(width, height);
    draw_triangles(rectangle(0, 0, float(width), kStatusBand), 0, 0, 0, 0.6f);
    draw_triangles(text_triangles(line, 6, 6), 1, 1, 1, 1);
    end("TextOverlay::draw");
}

void TextOverlay::draw_panel(const std::vector<std::string>& unwrapped, int width, int height,
                             PanelPlace place) {
    const auto lines = wrap_all(unwrapped, float(width) - 2 * kPadding - 16);
    const PanelColumns columns = split_columns(lines);
    const float box_w = columns.width + 2 * kPadding;
    const float box_h = float(lines.size()) * kLineHeight + 2 * kPadding - 4 * kScale;
    const bool centre = place == PanelPlace::Centre;
    const float x = centre ? std::max(0.0f, (float(width) - box_w) / 2) : 8;
    const float y = centre ? std::max(0.0f, (float(height) - box_h) / 2) : kStatusBand + 8;
    begin(width, height);
    draw_triangles(rectangle(x, y, box_w, box_h), 0.05f, 0.05f, 0.1f, 0.8f);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const float line_y = y + kPadding + float(i) * kLineHeight;
        draw_triangles(text_triangles(columns.first[i], x + kPadding, line_y), 1, 1, 1, 1);
        if (!columns.second[i].empty())
            draw_triangles(
                text_triangles(columns.second[i], x + kPadding + columns.second_x, line_y), 1, 1, 1,
                1);
    }
    end("TextOverlay::draw_panel");
}

}  // namespace volpaint
