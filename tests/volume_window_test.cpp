// A window read from a source (a box and the reach of the features around it, placed in the
// source's grid) gives its voxels the features and probabilities the whole volume gives them, bit
// for bit: how a volume too big to hold is painted on, sliced and classified.
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "common/classify/classify.h"
#include "common/classify/slice_geometry.h"
#include "common/features/features.h"
#include "common/volume/in_memory_source.h"
#include "common/volume/phantom.h"
#include "common/volume/volume_window.h"
#include "tests/render_fixtures.h"

namespace volpaint {
namespace {

struct Scene {
    std::shared_ptr<const Volume> volume;
    InMemorySource source;
    FeatureSpec spec = FeatureSpec::recommended_scalar();
    WeightSet weights;
    explicit Scene(std::shared_ptr<const Volume> v)
        : volume(v), source(v), weights(test::random_weights(spec, 8, 7)) {}
};

std::shared_ptr<const Volume> head(int size) {
    return std::make_shared<const Volume>(make_head_phantom(size, 3).volume);
}

TEST(VolumeWindow, FeaturesOfAWindowsBoxEqualTheWholeVolumes) {
    Scene s(head(40));
    const auto inputs = s.spec.inputs();
    const std::int64_t reach = voxel_reach(inputs);
    EXPECT_GE(reach, 1);
    // One box inside, one against the faces (its reach cut by them).
    for (const VoxelBox box :
         {VoxelBox{{9, 12, 5}, {20, 17, 11}}, VoxelBox{{0, 30, 35}, {6, 40, 40}}}) {
        const Volume w = read_window(s.source, box, reach);
        std::vector<float> want(inputs.size()), got(inputs.size());
        for (std::int64_t z = box.lo[2]; z < box.hi[2]; ++z)
            for (std::int64_t y = box.lo[1]; y < box.hi[1]; ++y)
                for (std::int64_t x = box.lo[0]; x < box.hi[0]; ++x) {
                    extract_features(*s.volume, inputs, x, y, z, want);
                    extract_features(w, inputs, x - w.placement.origin[0],
                                     y - w.placement.origin[1], z - w.placement.origin[2], got);
                    ASSERT_EQ(got, want) << x << "," << y << "," << z;
                }
    }
}

// A window one voxel short of the reach no longer agrees: the test sees what the reach buys.
TEST(VolumeWindow, AWindowShortOfTheReachDiffers) {
    Scene s(head(40));
    const auto inputs = s.spec.inputs();
    const VoxelBox box{{15, 15, 15}, {16, 16, 16}};
    const Volume w = read_window(s.source, box, voxel_reach(inputs) - 1);
    std::vector<float> want(inputs.size()), got(inputs.size());
    extract_features(*s.volume, inputs, 15, 15, 15, want);
    extract_features(w, inputs, 15 - w.placement.origin[0], 15 - w.placement.origin[1],
                     15 - w.placement.origin[2], got);
    EXPECT_NE(got, want);
}

TEST(VolumeWindow, SlicesClassifiedOnAWindowEqualTheWholeVolumes) {
    Scene s(head(48));
    const std::int64_t reach = voxel_reach(s.spec.inputs());
    const Dims d = s.volume->dims();
    for (int axis = 0; axis < 3; ++axis)
        for (const std::int64_t index : {std::int64_t(0), std::int64_t(17), std::int64_t(47)}) {
            const auto [w, h] = slice_size(d, axis);
            std::vector<float> want(std::size_t(w * h)), got(want.size());
            classify_slice(*s.volume, s.spec, s.weights, axis, index, want);
            const Volume window = read_window(s.source, plane_box(d, axis, index), reach);
            classify_slice(window, s.spec, s.weights, axis, index - window.placement.origin[axis],
                           got);
            ASSERT_EQ(got, want) << "axis " << axis << " index " << index;
        }
}

// Slabs of planes classified on their windows make the whole volume's probabilities: how an
// export streams a volume it cannot hold.
TEST(VolumeWindow, SlabsClassifiedOnWindowsMakeTheWholeVolume) {
    Scene s(head(36));
    const std::int64_t reach = voxel_reach(s.spec.inputs());
    const Dims d = s.volume->dims();
    std::vector<float> want(std::size_t(d.count()));
    classify_volume(*s.volume, s.spec, s.weights, want);
    const std::int64_t plane = d.x * d.y;
    for (std::int64_t z0 = 0; z0 < d.z; z0 += 10) {
        const std::int64_t z1 = std::min(z0 + 10, d.z);
        const Volume window = read_window(s.source, {{0, 0, z0}, {d.x, d.y, z1}}, reach);
        const std::int64_t first = z0 - window.placement.origin[2];
        std::vector<float> got(std::size_t((z1 - z0) * plane));
        classify_planes(window, s.spec, s.weights, first, first + (z1 - z0), got);
        ASSERT_TRUE(std::equal(got.begin(), got.end(), want.begin() + z0 * plane)) << "z " << z0;
    }
}

TEST(VolumeWindow, AWindowOutsideTheVolumeIsRefusedByName) {
    Scene s(head(16));
    EXPECT_THROW(read_window(s.source, {{20, 0, 0}, {22, 2, 2}}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace volpaint
