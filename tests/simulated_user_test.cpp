// The simulated user of the corrective loop: its disks never paint a voxel of the wrong class,
// and the error-following user aims at the largest wrong region.
#include <random>

#include <gtest/gtest.h>

#include "common/volume/phantom.h"
#include "trainer/corrective/simulated_user.h"

namespace volpaint {
namespace {

TEST(SimulatedUser, ClippedDisksNeverPaintTheWrongClass) {
    const LabelVolume truth = make_head_phantom(32, 5).truth;
    const Dims d = truth.dims();
    std::mt19937 rng(7);
    std::int64_t kept_total = 0;
    for (int trial = 0; trial < 300; ++trial) {
        Stroke disk{.axis = int(rng() % 3),
                    .center = {std::int64_t(rng() % 32), std::int64_t(rng() % 32),
                               std::int64_t(rng() % 32)},
                    .radius = double(rng() % 7),
                    .paint = rng() % 2 ? Paint::Material : Paint::Background};
        std::int64_t of_its_class = 0;
        for (const std::int64_t i : stroke_voxels(disk, d))
            of_its_class += (truth.data()[std::size_t(i)] != 0) == (disk.paint == Paint::Material);
        const std::vector<Stroke> kept = clip_to_truth(disk, truth);
        EXPECT_EQ(std::int64_t(kept.size()), of_its_class);
        for (const Stroke& s : kept) {
            EXPECT_EQ(s.paint, disk.paint);
            EXPECT_EQ(s.radius, 0);
            EXPECT_EQ(s.center[disk.axis], disk.center[disk.axis]);  // on the disk's slice
            const bool material = truth.at(s.center[0], s.center[1], s.center[2]) != 0;
            EXPECT_EQ(material, disk.paint == Paint::Material) << "painted the wrong class";
        }
        kept_total += std::int64_t(kept.size());
    }
    EXPECT_GT(kept_total, 1000);  // the trials did paint
}

TEST(SimulatedUser, TheErrorUserPaintsTheLargestWrongRegionsWithTheirLabels) {
    const Dims d{40, 40, 40};
    LabelVolume truth(d);
    std::vector<float> p(std::size_t(d.count()), 0.0f);
    for (std::int64_t z = 10; z < 30; ++z)  // the structure: a cube, classified right...
        for (std::int64_t y = 10; y < 30; ++y)
            for (std::int64_t x = 10; x < 30; ++x) {
                truth.at(x, y, z) = 1;
                p[truth.index(x, y, z)] = 0.9f;
            }
    for (std::int64_t y = 0; y < 9; ++y)  // ...but for a false positive slab beside it
        for (std::int64_t x = 0; x < 9; ++x) p[truth.index(x, y, 20)] = 0.8f;
    for (std::int64_t y = 20; y < 23; ++y)  // and a small false negative hole on the same slice
        for (std::int64_t x = 20; x < 23; ++x) p[truth.index(x, y, 20)] = 0.1f;
    const SimulatedUserOptions options;
    const std::vector<Stroke> disks = disks_at_errors(p, truth, options);
    std::vector<Stroke> on_z;
    for (const Stroke& s : disks)
        if (s.axis == 2) on_z.push_back(s);
    ASSERT_EQ(on_z.size(), 2u);  // two wrong regions on the slice with most wrong voxels
    EXPECT_EQ(on_z[0].center, (std::array<std::int64_t, 3>{4, 4, 20}));  // the slab's middle
    EXPECT_EQ(on_z[0].paint, Paint::Background);
    EXPECT_EQ(on_z[0].radius, 4);
    EXPECT_EQ(on_z[1].center, (std::array<std::int64_t, 3>{21, 21, 20}));
    EXPECT_EQ(on_z[1].paint, Paint::Material);
}

// The dragging user paints the same regions as drags: along a long thin false positive, dabs
// half a brush apart from one end to the other, every one inside the strip.
TEST(SimulatedUser, TheDraggingUserDragsAlongEachWrongRegion) {
    LabelVolume truth(Dims{40, 40, 40});
    for (std::int64_t z = 15; z < 25; ++z)
        for (std::int64_t y = 15; y < 25; ++y)
            for (std::int64_t x = 15; x < 25; ++x) truth.at(x, y, z) = 1;
    std::vector<float> p(truth.data().size(), 0.0f);
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = truth.data()[i] ? 0.9f : 0.1f;
    for (std::int64_t x = 2; x < 32; ++x)  // a strip 30 voxels long, 3 wide, called material
        for (std::int64_t y = 4; y < 7; ++y) p[truth.index(x, y, 20)] = 0.8f;
    SimulatedUserOptions options;
    options.drags = true;
    options.disk_radius = 2;
    const auto drags = drags_at_errors(p, truth, options);
    const std::vector<Stroke>* strip = nullptr;
    for (const auto& d : drags)
        if (d.front().axis == 2) strip = &d;
    ASSERT_NE(strip, nullptr);
    EXPECT_EQ(strip->size(), 30u);  // 29 voxels end to end, a dab each (spacing max(0.5, 1))
    for (const Stroke& dab : *strip) {
        EXPECT_EQ(dab.paint, Paint::Background);
        EXPECT_EQ(dab.center[1], 5);  // along the strip's middle row
        EXPECT_EQ(dab.center[2], 20);
        EXPECT_GE(dab.center[0], 2);
        EXPECT_LE(dab.center[0], 31);
    }
    EXPECT_EQ(strip->front().center[0], 2);
    EXPECT_EQ(strip->back().center[0], 31);
}

TEST(SimulatedUser, SuggestionDisksTakeTheirLabelFromTheTruth) {
    LabelVolume truth(Dims{8, 8, 8});
    truth.at(2, 3, 4) = 1;
    const std::vector<Suggestion> s{{.axis = 1, .voxel = {2, 3, 4}, .score = 2},
                                    {.axis = 0, .voxel = {6, 6, 6}, .score = 1}};
    const auto disks = disks_at_suggestions(s, truth, {});
    ASSERT_EQ(disks.size(), 2u);
    EXPECT_EQ(disks[0].paint, Paint::Material);
    EXPECT_EQ(disks[0].axis, 1);
    EXPECT_EQ(disks[1].paint, Paint::Background);
    EXPECT_THROW(simulated_user_from_string("oracle"), std::invalid_argument);
}

}  // namespace
}  // namespace volpaint
