// Slices shown the right way round (trainer/window/slice_orientation.h): an RAS, an LAS and a
// sagittally stored (axes permuted) copy of one scan show the same anatomy at the same screen
// point, so a stroke there paints the same world spot; labels follow the convention.
#include <gtest/gtest.h>

#include <cmath>

#include "trainer/window/slice_orientation.h"

namespace volpaint {
namespace {

constexpr int kN = 10;  // a 10^3 volume of 1 mm voxels, centred on the world origin

// voxel (i, j, k) = world (s_x * (i - 4.5), ...) with the voxel axes in `order` (voxel axis v
// runs along world axis order[v]) and `sign` per voxel axis.
Affine affine(std::array<int, 3> order, std::array<double, 3> sign) {
    Affine m{};
    for (int v = 0; v < 3; ++v) {
        m[order[v]][v] = sign[v];
        m[order[v]][3] = -sign[v] * 4.5;
    }
    return m;
}

// The world point a screen point (sx, sy in [0, 1]) of `plane` shows, cutting at world height
// `at` along the plane's normal, for a volume with voxel-to-world m.
std::array<double, 3> world_under(const Affine& m, Plane plane, float sx, float sy, double at,
                                  Convention c) {
    const SliceFrame f = slice_frame(axis_codes(m), plane, c);
    const auto [fa, fb] = slice_fractions(f, sx, sy);
    const int lower = f.normal == 0 ? 1 : 0, higher = f.normal == 2 ? 1 : 2;
    std::array<double, 3> voxel{};
    voxel[lower] = std::floor(fa * kN);
    voxel[higher] = std::floor(fb * kN);
    // The slice index whose voxel centre lies at world height `at` along the normal's axis.
    const int normal_world = axis_codes(m).world[f.normal];
    voxel[f.normal] = (at - m[normal_world][3]) / m[normal_world][f.normal];
    return world_of(m, voxel[0], voxel[1], voxel[2]);
}

TEST(SliceOrientation, RasLasAndPermutedCopiesShowTheSameWorldSpot) {
    const Affine ras = affine({0, 1, 2}, {1, 1, 1});
    const Affine las = affine({0, 1, 2}, {-1, 1, 1});
    const Affine sagittal = affine({1, 2, 0}, {1, -1, 1});  // voxel i along A, j along I
    for (Convention c : {Convention::Radiological, Convention::Neurological})
        for (Plane p : {Plane::Sagittal, Plane::Coronal, Plane::Axial})
            for (float sx : {0.13f, 0.52f, 0.91f})
                for (float sy : {0.07f, 0.66f}) {
                    const auto a = world_under(ras, p, sx, sy, 0.5, c);
                    const auto b = world_under(las, p, sx, sy, 0.5, c);
                    const auto d = world_under(sagittal, p, sx, sy, 0.5, c);
                    for (int k = 0; k < 3; ++k) {
                        EXPECT_NEAR(a[k], b[k], 1e-9) << "plane " << int(p) << " axis " << k;
                        EXPECT_NEAR(a[k], d[k], 1e-9) << "plane " << int(p) << " axis " << k;
                    }
                }
}

TEST(SliceOrientation, RadiologicalPutsThePatientsRightOnTheScreensLeft) {
    const Affine ras = affine({0, 1, 2}, {1, 1, 1});
    const SliceFrame radiological =
        slice_frame(axis_codes(ras), Plane::Axial, Convention::Radiological);
    EXPECT_EQ(radiological.horizontal, (std::array<char, 2>{'R', 'L'}));
    EXPECT_EQ(radiological.vertical, (std::array<char, 2>{'A', 'P'}));
    // The screen's left edge shows the largest x, the patient's right in RAS+.
    EXPECT_GT(world_under(ras, Plane::Axial, 0.02f, 0.5f, 0.5, Convention::Radiological)[0], 4.0);
    const SliceFrame neurological =
        slice_frame(axis_codes(ras), Plane::Axial, Convention::Neurological);
    EXPECT_EQ(neurological.horizontal, (std::array<char, 2>{'L', 'R'}));
    EXPECT_LT(world_under(ras, Plane::Axial, 0.02f, 0.5f, 0.5, Convention::Neurological)[0], -4.0);
    const SliceFrame coronal =
        slice_frame(axis_codes(ras), Plane::Coronal, Convention::Radiological);
    EXPECT_EQ(coronal.vertical, (std::array<char, 2>{'S', 'I'}));
    const SliceFrame sagittal =
        slice_frame(axis_codes(ras), Plane::Sagittal, Convention::Radiological);
    EXPECT_EQ(sagittal.horizontal, (std::array<char, 2>{'P', 'A'}));
}

TEST(SliceOrientation, ScreenAndSliceFractionsAreInverse) {
    const SliceFrame f = slice_frame(axis_codes(affine({1, 2, 0}, {1, -1, 1})), Plane::Axial,
                                     Convention::Radiological);
    const auto [fa, fb] = slice_fractions(f, 0.3f, 0.8f);
    const auto [sx, sy] = screen_fractions(f, fa, fb);
    EXPECT_NEAR(sx, 0.3f, 1e-6);
    EXPECT_NEAR(sy, 0.8f, 1e-6);
    EXPECT_THROW(parse_convention("upside-down"), std::invalid_argument);
}

}  // namespace
}  // namespace volpaint
