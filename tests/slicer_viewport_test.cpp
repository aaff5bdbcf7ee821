// A zoomed slicer's arithmetic: the pan that brings the suggestion's ring into the pane, and the
// classified pane placed to show the slice pane's very field of view.
#include <gtest/gtest.h>

#include "trainer/window/slicer_viewport.h"

namespace volpaint {
namespace {

const ScreenRect kPane{{100, 50}, {500, 350}};  // 400 x 300, centre (300, 200)

TEST(SlicerViewport, APointAlreadyWellInsideKeepsThePan) {
    const ImVec2 pan = pan_to_show({-30, 12}, {260, 180}, kPane, 20);
    EXPECT_FLOAT_EQ(pan.x, -30);
    EXPECT_FLOAT_EQ(pan.y, 12);
}

TEST(SlicerViewport, APointOutsideIsCentred) {
    // 900 is right of the pane: the picture moves left by 600, up by 100.
    const ImVec2 pan = pan_to_show({-30, 12}, {900, 300}, kPane, 20);
    EXPECT_FLOAT_EQ(pan.x, -630);
    EXPECT_FLOAT_EQ(pan.y, -88);
}

TEST(SlicerViewport, APointInsideButWithinTheMarginIsCentred) {
    // 10 pixels from the left edge, the ring (margin 20) would be cut.
    const ImVec2 pan = pan_to_show({0, 0}, {110, 200}, kPane, 20);
    EXPECT_FLOAT_EQ(pan.x, 190);
    EXPECT_FLOAT_EQ(pan.y, 0);
    // Moving the picture by the new pan puts the point at the pane's centre.
    EXPECT_FLOAT_EQ(110 + pan.x, 300);
    EXPECT_FLOAT_EQ(200 + pan.y, 200);
}

TEST(SlicerViewport, AnUndrawnPaneKeepsThePan) {
    const ImVec2 pan = pan_to_show({5, 6}, {900, 900}, ScreenRect{}, 20);
    EXPECT_FLOAT_EQ(pan.x, 5);
    EXPECT_FLOAT_EQ(pan.y, 6);
}

// The part of the picture a pane shows, as fractions of the picture: (left, top, right, bottom).
std::array<float, 4> seen_fractions(const ScreenRect& pane, const ScreenRect& image) {
    return {(pane.min.x - image.min.x) / image.width(), (pane.min.y - image.min.y) / image.height(),
            (pane.max.x - image.min.x) / image.width(),
            (pane.max.y - image.min.y) / image.height()};
}

TEST(SlicerViewport, TheClassifiedPaneShowsTheSliceFieldOfView) {
    // Zoomed 3x and panned: the picture overhangs the pane on every side but the bottom.
    const ScreenRect image{{-250, -300}, {950, 600}};
    const ImVec2 other_min{520, 65};
    const float scale = 0.9f;
    const ScreenRect other_pane{other_min, {other_min.x + 400 * scale, other_min.y + 300 * scale}};
    const ScreenRect other = same_field_of_view(kPane, image, other_min, scale);
    const auto seen = seen_fractions(kPane, image), other_seen = seen_fractions(other_pane, other);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(seen[i], other_seen[i], 1e-5f) << "edge " << i;
    EXPECT_FLOAT_EQ(other.width(), image.width() * scale);
    // A point of the slice pane lands where the same part of the picture is on the other.
    const ImVec2 p = carried_point(kPane, {300, 200}, other_min, scale);
    EXPECT_FLOAT_EQ(p.x, 520 + 200 * scale);
    EXPECT_FLOAT_EQ(p.y, 65 + 150 * scale);
}

}  // namespace
}  // namespace volpaint
