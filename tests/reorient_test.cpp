#include <gtest/gtest.h>

#include "common/volume/orientation.h"
#include "common/volume/reorient.h"
#include "tests/volume_values.h"

namespace volpaint {
namespace {

// A 4 x 3 x 2 volume whose voxels hold their own index, on the given matrix.
Volume indexed_volume(const Affine& m) {
    Volume v({4, 3, 2}, 1, spacing_of(m));
    for (std::size_t i = 0; i < v.floats().size(); ++i) v.floats()[i] = static_cast<float>(i);
    v.orientation = orientation_from_affine(m);
    return v;
}

std::array<double, 3> world(const Affine& m, double i, double j, double k) {
    std::array<double, 3> w{};
    for (int r = 0; r < 3; ++r) w[r] = m[r][0] * i + m[r][1] * j + m[r][2] * k + m[r][3];
    return w;
}

// Every voxel must keep its value at its world position.
void expect_same_world(const Volume& before, const Affine& was, const Volume& after) {
    const Affine now = voxel_to_world(after.orientation, after.spacing());
    for (std::int64_t z = 0; z < after.dims().z; ++z)
        for (std::int64_t y = 0; y < after.dims().y; ++y)
            for (std::int64_t x = 0; x < after.dims().x; ++x) {
                const auto p = world(now, double(x), double(y), double(z));
                bool found = false;
                for (std::int64_t k = 0; k < before.dims().z && !found; ++k)
                    for (std::int64_t j = 0; j < before.dims().y && !found; ++j)
                        for (std::int64_t i = 0; i < before.dims().x && !found; ++i) {
                            const auto q = world(was, double(i), double(j), double(k));
                            if (std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) +
                                    std::abs(p[2] - q[2]) <
                                1e-4) {
                                EXPECT_EQ(after.at(x, y, z), before.at(i, j, k));
                                found = true;
                            }
                        }
                EXPECT_TRUE(found) << x << "," << y << "," << z;
            }
}

TEST(Reorient, RowsStoredBottomUpComeBackInRasOrder) {
    const Affine flipped_y = {{{1, 0, 0, -90}, {0, -1, 0, 91}, {0, 0, 1, -71}}};
    const Volume before = indexed_volume(flipped_y);
    Volume v = before;
    ASSERT_TRUE(reorient_to_closest_ras(v));
    EXPECT_EQ(v.dims(), before.dims());
    EXPECT_EQ(v.at(0, 0, 0), before.at(0, 2, 0));
    const Affine now = voxel_to_world(v.orientation, v.spacing());
    EXPECT_DOUBLE_EQ(now[1][1], 1.0);
    EXPECT_DOUBLE_EQ(now[1][3], 89.0);  // the old last row, 91 - 2
    expect_same_world(before, flipped_y, v);
}

TEST(Reorient, SwappedAndFlippedAxesComeBackAndRasIsLeftAlone) {
    // Stored axis 0 runs to -z, 1 to +x, 2 to -y, with 2 mm along the first.
    const Affine swapped = {{{0, 1, 0, 5}, {0, 0, -1, 7}, {-2, 0, 0, 9}}};
    const Volume before = indexed_volume(swapped);
    Volume v = before;
    ASSERT_TRUE(reorient_to_closest_ras(v));
    EXPECT_EQ(v.dims(), (Dims{3, 2, 4}));
    EXPECT_EQ(v.spacing(), (Spacing{1, 1, 2}));
    expect_same_world(before, swapped, v);
    Volume again = v;
    EXPECT_FALSE(reorient_to_closest_ras(again));
    EXPECT_EQ(test::values_of(again), test::values_of(v));
}

}  // namespace
}  // namespace volpaint
