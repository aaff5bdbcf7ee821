// A mask or label map as paint (trainer/batch/mask_strokes.h): disks wholly inside the region are
// material, disks wholly outside are not; one label of a map is its own region.
#include <gtest/gtest.h>

#include "common/paint/paint_layer.h"
#include "trainer/batch/mask_strokes.h"

namespace volpaint {
namespace {

// A 40^3 map: label 1 a ball of radius 10 at (14, 20, 20), label 2 a ball of radius 8 at
// (30, 20, 20), background 0.
LabelVolume two_balls() {
    LabelVolume m(Dims{40, 40, 40});
    for (std::int64_t z = 0; z < 40; ++z)
        for (std::int64_t y = 0; y < 40; ++y)
            for (std::int64_t x = 0; x < 40; ++x) {
                const auto d2 = [&](double cx, double r) {
                    return (x - cx) * (x - cx) + (y - 20.0) * (y - 20.0) +
                               (z - 20.0) * (z - 20.0) <=
                           r * r;
                };
                m.at(x, y, z) = d2(14, 10) ? 1 : d2(30, 8) ? 2 : 0;
            }
    return m;
}

// Every voxel a stroke paints, with the value the map holds there.
std::vector<std::uint8_t> painted_values(const LabelVolume& m, const Stroke& s) {
    std::vector<std::uint8_t> out;
    for (std::int64_t i : stroke_voxels(s, m.dims())) out.push_back(m.data()[std::size_t(i)]);
    return out;
}

TEST(MaskStrokes, DisksStayOnTheirSideOfTheRegion) {
    const LabelVolume m = two_balls();
    const auto strokes =
        strokes_from_mask(m, {.label = 2, .disks_per_slice = 4, .radius = 2}, "two balls:2");
    int material = 0, background = 0;
    for (const Stroke& s : strokes) {
        const auto values = painted_values(m, s);
        ASSERT_FALSE(values.empty());
        for (std::uint8_t v : values) {
            if (s.paint == Paint::Material) {
                EXPECT_EQ(v, 2) << "a material disk left label 2";
            } else {
                EXPECT_NE(v, 2) << "a background disk entered it";
            }
        }
        (s.paint == Paint::Material ? material : background)++;
    }
    EXPECT_GT(material, 3);  // on three slices through the ball's centre
    EXPECT_GT(background, 3);
}

TEST(MaskStrokes, AnEmptyRegionOrAMissingLabelIsRefusedByName) {
    const LabelVolume m = two_balls();
    try {
        strokes_from_mask(m, {.label = 7}, "atlas.nii.gz:7");
        FAIL() << "label 7 is not in the map";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("atlas.nii.gz:7"), std::string::npos) << e.what();
    }
    EXPECT_THROW(strokes_from_mask(LabelVolume(Dims{8, 8, 8}), {}, "empty"), std::invalid_argument);
    EXPECT_EQ(parse_mask_source("aal.nii.gz:77"), (std::pair<std::string, int>{"aal.nii.gz", 77}));
    EXPECT_EQ(parse_mask_source("mask.nii.gz"), (std::pair<std::string, int>{"mask.nii.gz", 0}));
    EXPECT_THROW(parse_mask_source("aal.nii.gz:0"), std::invalid_argument);
}

}  // namespace
}  // namespace volpaint
