#include "trainer/engine/slice_image.h"

#include <algorithm>
#include <cmath>

#include "common/classify/slice_geometry.h"

namespace volpaint {

namespace {

std::uint8_t to_byte(float v) {
    return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 255.0f) + 0.5f);
}

// Digits and '.' in a 3 x 5 pixel font, one row per 3 bits, for the colour bar's labels.
constexpr std::array<std::uint16_t, 11> kGlyphs = {
    0b111101101101111, 0b010110010010111, 0b111001111100111, 0b111001111001111,
    0b101101111001001, 0b111100111001111, 0b111100111101111, 0b111001001001001,
    0b111101111101111, 0b111101111001111, 0b000000000000010,
};

void draw_text(RgbImage& img, int x, int y, const std::string& text, int scale) {
    for (char ch : text) {
        const int g = ch == '.' ? 10 : ch - '0';
        if (g < 0 || g > 10) continue;
        for (int row = 0; row < 5; ++row)
            for (int col = 0; col < 3; ++col) {
                if (!((kGlyphs[g] >> (14 - (row * 3 + col))) & 1)) continue;
                for (int dy = 0; dy < scale; ++dy)
                    for (int dx = 0; dx < scale; ++dx) {
                        const int px = x + col * scale + dx, py = y + row * scale + dy;
                        if (px < 0 || py < 0 || px >= img.width || py >= img.height) continue;
                        std::fill_n(img.pixel(px, py), 3, std::uint8_t{235});
                    }
            }
        x += 4 * scale;
    }
}

}  // namespace

std::array<std::uint8_t, 3> probability_colour(float p) {
    if (!(p >= 0)) p = 0;  // NaN too
    p = std::min(p, 1.0f);
    // Stops of the paper's bar: blue, red, green, pink.
    constexpr float kStops[4][3] = {{30, 60, 230}, {220, 40, 30}, {40, 190, 60}, {255, 110, 200}};
    const float t = p * 3.0f;
    const int i = std::min(2, static_cast<int>(t));
    const float f = t - static_cast<float>(i);
    return {to_byte(kStops[i][0] + f * (kStops[i + 1][0] - kStops[i][0])),
            to_byte(kStops[i][1] + f * (kStops[i + 1][1] - kStops[i][1])),
            to_byte(kStops[i][2] + f * (kStops[i + 1][2] - kStops[i][2]))};
}

std::array<std::uint8_t, 3> uncertainty_colour(float p) {
    if (!(p >= 0)) p = 0;
    const float u = 1.0f - std::abs(std::min(p, 1.0f) - 0.5f) * 2.0f;  // 1 at p = 0.5
    return {to_byte(255 * u), to_byte(220 * u * u), to_byte(40 * u)};
}

RgbImage grey_slice(const Volume& volume, int axis, std::int64_t index,
                    std::pair<float, float> range, int stride) {
    const auto [sw, sh] = slice_size(volume.dims(), axis);
    const std::int64_t k = std::max(1, stride), w = (sw + k - 1) / k, h = (sh + k - 1) / k;
    RgbImage img(static_cast<int>(w), static_cast<int>(h));
    const auto [lo, hi] = range;
    const float scale = hi > lo ? 255.0f / (hi - lo) : 0.0f;
    for (std::int64_t v = 0; v < h; ++v)
        for (std::int64_t u = 0; u < w; ++u) {
            const auto [x, y, z] = slice_voxel(axis, index, u * k, v * k);
            std::uint8_t* px = img.pixel(static_cast<int>(u), static_cast<int>(h - 1 - v));
            for (int c = 0; c < 3; ++c)
                px[c] = to_byte((volume.at(x, y, z, c % volume.channels()) - lo) * scale);
        }
    return img;
}

// Why hatching for "not material": an anatomist reads a solid fill as "this is the structure"
// and a hatched one as "looked at, and excluded", as drawings and maps mark cut-away or
// excluded areas. The same hue keeps each "not" tied to its material when several are painted;
// a neutral grey would sink into the grey scan, and a second hue would read as another material.
// The faint fill between the stripes keeps a small dab's extent visible.
void tint_with_paint(RgbImage& img, const PaintLayer& paint, int axis, std::int64_t index,
                     const std::array<float, 3>& colour, float strength,
                     std::array<int, 2> factor) {
    const std::array<float, 3> tint{255 * colour[0], 255 * colour[1], 255 * colour[2]};
    const Dims& d = paint.dims();
    const int fu = std::max(1, factor[0]), fv = std::max(1, factor[1]);
    const auto blend = [&](std::int64_t u, std::int64_t v, Paint p) {
        const float f = p == Paint::Material || on_hatch_stripe(u, v) ? strength : 0.2f * strength;
        std::uint8_t* px = img.pixel(static_cast<int>(u), img.height - 1 - static_cast<int>(v));
        for (int c = 0; c < 3; ++c) px[c] = to_byte((1 - f) * px[c] + f * tint[c]);
    };
    // A coarser picture's pixel covers several painted voxels: it is blended once, as material
    // where any of them is.
    std::vector<std::uint8_t> coarse;
    if (fu > 1 || fv > 1) coarse.assign(std::size_t(img.width) * std::size_t(img.height), 0);
    for (const std::int64_t linear : paint.painted_on_plane(axis, index)) {
        const std::array<std::int64_t, 3> xyz{linear % d.x, (linear / d.x) % d.y,
                                              linear / (d.x * d.y)};
        // The slice's (u, v) are the two in-plane axes in slice_voxel's order.
        const std::int64_t u = axis == 0 ? xyz[1] : xyz[0], v = axis == 2 ? xyz[1] : xyz[2];
        const Paint p = paint.at(linear);
        if (coarse.empty()) {
            blend(u, v, p);
            continue;
        }
        const std::int64_t cu = std::min<std::int64_t>(u / fu, img.width - 1),
                           cv = std::min<std::int64_t>(v / fv, img.height - 1);
        std::uint8_t& seen = coarse[std::size_t(cv * img.width + cu)];
        seen = std::max<std::uint8_t>(seen, p == Paint::Material ? 2 : 1);
    }
    for (std::size_t i = 0; i < coarse.size(); ++i)
        if (coarse[i] != 0)
            blend(std::int64_t(i) % img.width, std::int64_t(i) / img.width,
                  coarse[i] == 2 ? Paint::Material : Paint::Background);
}

RgbImage probability_slice(std::span<const float> probability, Dims dims, int axis,
                           bool uncertainty) {
    const auto [w, h] = slice_size(dims, axis);
    RgbImage img(static_cast<int>(w), static_cast<int>(h));
    for (std::int64_t v = 0; v < h; ++v)
        for (std::int64_t u = 0; u < w; ++u) {
            const float p = probability[static_cast<std::size_t>(v * w + u)];
            const auto c = uncertainty ? uncertainty_colour(p) : probability_colour(p);
            std::copy(c.begin(), c.end(),
                      img.pixel(static_cast<int>(u), static_cast<int>(h - 1 - v)));
        }
    return img;
}

RgbImage with_colour_bar(const RgbImage& image, bool uncertainty) {
    const int scale = std::max(1, image.height / 120);
    const int bar_width = 6 * scale + 4, label_width = 13 * scale + 4;
    RgbImage out(image.width + bar_width + label_width, std::max(image.height, 20 * scale));
    for (int y = 0; y < image.height; ++y)
        std::copy_n(&image.rgb[std::size_t(y) * image.width * 3], image.width * 3, out.pixel(0, y));
    const int top = 3 * scale, bottom = out.height - 3 * scale;
    for (int y = top; y < bottom; ++y) {
        const float p = 1.0f - float(y - top) / float(bottom - top - 1);
        const auto c = uncertainty ? uncertainty_colour(p) : probability_colour(p);
        for (int x = image.width + 4; x < image.width + bar_width; ++x)
            std::copy(c.begin(), c.end(), out.pixel(x, y));
    }
    const int text_x = image.width + bar_width + 2;
    draw_text(out, text_x, top, "1", scale);
    draw_text(out, text_x, (top + bottom) / 2 - 2 * scale, "0.5", scale);
    draw_text(out, text_x, bottom - 5 * scale, "0", scale);
    return out;
}

RgbImage side_by_side(const std::vector<RgbImage>& images) {
    constexpr int kGap = 4;
    int width = 0, height = 0;
    for (const auto& im : images) {
        width += im.width + kGap;
        height = std::max(height, im.height);
    }
    RgbImage out(std::max(0, width - kGap), height);
    std::fill(out.rgb.begin(), out.rgb.end(), std::uint8_t{24});
    int x0 = 0;
    for (const auto& im : images) {
        for (int y = 0; y < im.height; ++y)
            std::copy_n(&im.rgb[std::size_t(y) * im.width * 3], im.width * 3, out.pixel(x0, y));
        x0 += im.width + kGap;
    }
    return out;
}

}  // namespace volpaint
