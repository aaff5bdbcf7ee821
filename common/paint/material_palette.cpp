#include "common/paint/material_palette.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace volpaint {

namespace {

constexpr Rgb byte_colour(int r, int g, int b) {
    return {float(r) / 255.0f, float(g) / 255.0f, float(b) / 255.0f};
}

constexpr std::array<Rgb, 8> kSet1 = {
    byte_colour(247, 129, 191),  // pink
    byte_colour(228, 26, 28),    // red
    byte_colour(55, 126, 184),   // blue
    byte_colour(77, 175, 74),    // green
    byte_colour(152, 78, 163),   // purple
    byte_colour(255, 127, 0),    // orange
    byte_colour(255, 255, 51),   // yellow
    byte_colour(166, 86, 40),    // brown
};

// Within this of a palette colour on every channel, a colour reads as that one.
constexpr float kSameColour = 0.08f;

bool close(const Rgb& a, const Rgb& b) {
    for (std::size_t c = 0; c < 3; ++c)
        if (std::abs(a[c] - b[c]) > kSameColour) return false;
    return true;
}

}  // namespace

std::span<const Rgb> material_palette() {
    return kSet1;
}

Rgb next_material_colour(std::span<const Rgb> used) {
    std::vector<int> uses(kSet1.size(), 0);
    for (std::size_t i = 0; i < kSet1.size(); ++i)
        uses[i] = static_cast<int>(std::count_if(used.begin(), used.end(),
                                                 [&](const Rgb& u) { return close(u, kSet1[i]); }));
    return kSet1[std::size_t(std::min_element(uses.begin(), uses.end()) - uses.begin())];
}

}  // namespace volpaint
