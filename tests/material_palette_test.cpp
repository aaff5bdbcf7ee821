// New materials' colours (common/paint/material_palette.h): distinct, in a fixed order, skipping
// colours already in use.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/paint/material_palette.h"

namespace volpaint {
namespace {

// The largest channel difference: what the palette compares colours by.
float distance(const Rgb& a, const Rgb& b) {
    float d = 0;
    for (std::size_t c = 0; c < 3; ++c) d = std::max(d, std::abs(a[c] - b[c]));
    return d;
}

TEST(MaterialPalette, TheFirstColoursAreDistinctAndFixed) {
    std::vector<Rgb> used;
    for (std::size_t n = 0; n < material_palette().size(); ++n) {
        const Rgb next = next_material_colour(used);
        for (const Rgb& u : used) EXPECT_GT(distance(next, u), 0.2f) << "colour " << n;
        EXPECT_EQ(next, material_palette()[n]);  // the same order every time: not random
        used.push_back(next);
    }
}

TEST(MaterialPalette, ColoursInUseAreSkipped) {
    const auto palette = material_palette();
    // The user recoloured the first material to (about) the palette's second colour.
    const Rgb near_second{palette[1][0] - 0.03f, palette[1][1] + 0.02f, palette[1][2]};
    EXPECT_EQ(next_material_colour(std::vector<Rgb>{near_second}), palette[0]);
    EXPECT_EQ(next_material_colour(std::vector<Rgb>{palette[0], near_second}), palette[2]);
    // A colour far from all of them takes nothing.
    EXPECT_EQ(next_material_colour(std::vector<Rgb>{{0.5f, 0.5f, 0.5f}}), palette[0]);
}

TEST(MaterialPalette, OnceAllAreTakenTheLeastUsedComesNext) {
    std::vector<Rgb> used(material_palette().begin(), material_palette().end());
    used.push_back(material_palette()[0]);
    EXPECT_EQ(next_material_colour(used), material_palette()[1]);
}

}  // namespace
}  // namespace volpaint
