// The corrective loop's geometry: connected regions of a slice, their deepest points, the
// distance transform under them, and the choice of slices.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "trainer/corrective/distance_transform.h"
#include "trainer/corrective/slice_choice.h"
#include "trainer/corrective/slice_regions.h"

namespace volpaint {
namespace {

SliceMask empty_mask(std::int64_t w, std::int64_t h) {
    return {.width = w, .height = h, .on = std::vector<std::uint8_t>(std::size_t(w * h), 0)};
}

void fill_rect(SliceMask& m, std::int64_t u0, std::int64_t v0, std::int64_t u1, std::int64_t v1) {
    for (std::int64_t v = v0; v <= v1; ++v)
        for (std::int64_t u = u0; u <= u1; ++u) m.on[std::size_t(v * m.width + u)] = 1;
}

TEST(SliceRegions, TheLargestRegionComesFirstWithItsCentreInside) {
    SliceMask m = empty_mask(40, 30);
    fill_rect(m, 1, 1, 4, 4);             // 16 pixels
    fill_rect(m, 20, 10, 30, 20);         // 121 pixels, centre (25, 15)
    fill_rect(m, 10, 25, 16, 27);         // 21 pixels, a bar
    m.on[std::size_t(29 * 40 + 39)] = 1;  // one pixel in the corner
    const auto regions = connected_regions(m);
    ASSERT_EQ(regions.size(), 4u);
    EXPECT_EQ(regions[0].pixels, 121);
    EXPECT_EQ(regions[0].u, 25);
    EXPECT_EQ(regions[0].v, 15);
    EXPECT_FLOAT_EQ(regions[0].depth, 6.0f);  // five pixels to the border, the sixth beyond it
    EXPECT_EQ(regions[1].pixels, 21);
    EXPECT_EQ(regions[1].v, 26);  // the bar's middle row
    EXPECT_EQ(regions[2].pixels, 16);
    EXPECT_EQ(regions[3].pixels, 1);
    EXPECT_EQ(regions[3].u, 39);
}

TEST(SliceRegions, AnLShapedRegionGetsItsCentreOnTheRegion) {
    SliceMask m = empty_mask(30, 30);
    fill_rect(m, 2, 2, 6, 27);    // the upright
    fill_rect(m, 2, 23, 27, 27);  // the foot
    const auto regions = connected_regions(m);
    ASSERT_EQ(regions.size(), 1u);
    EXPECT_TRUE(m.on[std::size_t(regions[0].v * 30 + regions[0].u)]);
    EXPECT_FLOAT_EQ(regions[0].depth, 3.0f);
}

TEST(SliceRegions, WeightsRankRegionsByTheirSum) {
    SliceMask m = empty_mask(20, 10);
    fill_rect(m, 0, 0, 9, 9);    // 100 pixels of weight 0.1
    fill_rect(m, 15, 2, 17, 4);  // 9 pixels of weight 2
    std::vector<float> w(m.on.size(), 0.1f);
    for (std::int64_t v = 2; v <= 4; ++v)
        for (std::int64_t u = 15; u <= 17; ++u) w[std::size_t(v * 20 + u)] = 2.0f;
    const auto regions = connected_regions(m, w);
    ASSERT_EQ(regions.size(), 2u);
    EXPECT_EQ(regions[0].pixels, 9);
    EXPECT_NEAR(regions[0].weight, 18.0, 1e-4);
    EXPECT_EQ(regions[0].u, 16);
}

TEST(DistanceTransform, MatchesBruteForceIn3D) {
    const Dims d{7, 5, 6};
    std::mt19937 rng(3);
    std::vector<std::uint8_t> seed(std::size_t(d.count()));
    for (auto& s : seed) s = rng() % 17 == 0;
    const auto fast = squared_distance_to(seed, d);
    for (std::int64_t i = 0; i < d.count(); ++i) {
        float best = 1e30f;
        for (std::int64_t j = 0; j < d.count(); ++j) {
            if (!seed[std::size_t(j)]) continue;
            const float dx = float(i % d.x - j % d.x),
                        dy = float((i / d.x) % d.y - (j / d.x) % d.y),
                        dz = float(i / (d.x * d.y) - j / (d.x * d.y));
            best = std::min(best, dx * dx + dy * dy + dz * dz);
        }
        EXPECT_FLOAT_EQ(fast[std::size_t(i)], best) << "voxel " << i;
    }
}

TEST(SliceChoice, PicksTheHeaviestSliceInsideTheBox) {
    const Dims d{10, 10, 10};
    std::vector<float> w(std::size_t(d.count()), 0.0f);
    const auto at = [&](int x, int y, int z) -> float& {
        return w[std::size_t((z * 10 + y) * 10 + x)];
    };
    at(1, 1, 1) = 5;  // heavy, but outside the box below on every axis
    for (int y = 3; y < 7; ++y) at(4, y, 6) = 1;
    const std::array<AxisRange, 3> box{AxisRange{3, 7}, AxisRange{3, 7}, AxisRange{3, 7}};
    const auto best = heaviest_slices(d, w, box);
    EXPECT_EQ(best[0], 4);
    EXPECT_EQ(best[2], 6);
    const auto whole = heaviest_slices(d, w, {});  // an empty box: the whole axis
    EXPECT_EQ(whole[0], 1);                        // x = 1 holds 5, x = 4 holds 4
    const auto box_of_y = bounding_box(d, [&](std::int64_t i) { return w[std::size_t(i)] == 1; });
    EXPECT_EQ(box_of_y[1].lo, 3);
    EXPECT_EQ(box_of_y[1].hi, 6);
    EXPECT_EQ(box_of_y[0].lo, 4);
    EXPECT_EQ(box_of_y[0].hi, 4);
}

}  // namespace
}  // namespace volpaint
