// The slicers' grid (trainer/window/slicer_layout.h) follows the window's shape.
#include "trainer/window/slicer_layout.h"

#include <gtest/gtest.h>

namespace volpaint {
namespace {

TEST(SlicerLayout, AWideWindowGetsARowOfThree) {
    const SlicerGrid g = choose_slicer_grid({2200, 700}, 3, 1.1f);
    EXPECT_EQ(g.columns, 3);
    EXPECT_EQ(g.rows, 1);
    EXPECT_FLOAT_EQ(g.cell.x, 2200.0f / 3);
}

TEST(SlicerLayout, ATallWindowGetsAColumn) {
    const SlicerGrid g = choose_slicer_grid({900, 760}, 3, 2.2f);  // 1280 x 800 beside the panel
    EXPECT_EQ(g.columns, 1);
    EXPECT_EQ(g.rows, 3);
}

TEST(SlicerLayout, ASquareWindowGetsTwoByTwoForFourPanes) {
    const SlicerGrid g = choose_slicer_grid({1000, 1000}, 4, 1.1f);
    EXPECT_EQ(g.columns, 2);
    EXPECT_EQ(g.rows, 2);
}

TEST(SlicerLayout, SideBySideSlicesGoAcrossOnlyWhereThatShowsThemLarger) {
    // 2560 x 1440 at scale 2 beside the panel: a column of three (466 px tall) beats 2 x 2 (416).
    EXPECT_EQ(choose_slicer_grid({1830, 1400}, 3, 2.2f).columns, 1);
    // A cinema-wide window: three across (363 px) beats a column (200) and 2 x 2 (300).
    EXPECT_EQ(choose_slicer_grid({2400, 600}, 3, 2.2f).columns, 3);
}

TEST(SlicerLayout, NeverAnEmptyColumn) {
    for (float w = 100; w < 5000; w += 97) {
        const SlicerGrid g = choose_slicer_grid({w, 500}, 3, 1.5f);
        EXPECT_LT((g.columns - 1) * g.rows, 3) << w;
        EXPECT_GE(g.columns * g.rows, 3) << w;
    }
}

TEST(SlicerLayout, ASingleSliceGetsTheOneSlicerOfItsPlane) {
    EXPECT_EQ(slicers_to_show({64, 48, 1}), (std::array<bool, 3>{false, false, true}));
    EXPECT_EQ(slicers_to_show({1, 48, 30}), (std::array<bool, 3>{true, false, false}));
    EXPECT_EQ(slicers_to_show({181, 217, 181}), (std::array<bool, 3>{true, true, true}));
    EXPECT_EQ(slicers_to_show({2, 2, 2}), (std::array<bool, 3>{true, true, true}));
    // A line of voxels has no plane to show: all three rather than none.
    EXPECT_EQ(slicers_to_show({50, 1, 1}), (std::array<bool, 3>{true, true, true}));
    const SlicerGrid one = choose_slicer_grid({1000, 700}, 1, 2.2f);
    EXPECT_EQ(one.columns * one.rows, 1);
    EXPECT_FLOAT_EQ(one.cell.x, 1000.0f);
}

}  // namespace
}  // namespace volpaint
