// Voxel to world (common/volume/orientation.h) by NIfTI's three methods, and the cursor
// readout built on it (trainer/window/voxel_readout.h).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "common/volume/orientation.h"
#include "common/volume/volume_io.h"
#include "trainer/engine/engine.h"
#include "trainer/window/voxel_readout.h"

namespace volpaint {
namespace {

TEST(WorldGeometry, Colin27UsesItsSform) {
    const char* path = "/usr/share/mricron/templates/ch2.nii.gz";  // Debian mricron-data
    if (!std::ifstream(path)) GTEST_SKIP() << path << " is not installed";
    const Volume v = load_volume(path);
    // ch2.nii.gz: sform code 4, 1 mm axes, origin at (-90, -125, -71) mm (nibabel says so too).
    const auto w = world_of(voxel_to_world(v.orientation, v.spacing()), 90, 126, 72);
    EXPECT_NEAR(w[0], 0.0, 1e-4);
    EXPECT_NEAR(w[1], 1.0, 1e-4);
    EXPECT_NEAR(w[2], 1.0, 1e-4);
}

TEST(WorldGeometry, AQformQuaternionRotatesAndQfacFlipsK) {
    Volume v(Dims{4, 4, 4}, 1, Spacing{2, 3, 4});
    v.orientation.qform_code = 1;
    // 90 degrees about z: b = c = 0, d = sin(45°); then i runs along +y and j along -x.
    v.orientation.quatern_d = float(std::sqrt(0.5));
    v.orientation.qoffset_x = 10;
    v.orientation.qfac = -1;
    const Affine m = voxel_to_world(v.orientation, v.spacing());
    const auto w = world_of(m, 1, 1, 1);
    EXPECT_NEAR(w[0], 10.0 - 3.0, 1e-5);  // j (3 mm) along -x, plus the offset
    EXPECT_NEAR(w[1], 2.0, 1e-5);         // i (2 mm) along +y
    EXPECT_NEAR(w[2], -4.0, 1e-5);        // k (4 mm), flipped by qfac
}

TEST(WorldGeometry, WithoutOrientationTheSpacingAlone) {
    const Volume v(Dims{4, 4, 4}, 1, Spacing{0.5f, 1, 2});
    const auto w = world_of(voxel_to_world(v.orientation, v.spacing()), 2, 2, 2);
    EXPECT_DOUBLE_EQ(w[0], 1.0);
    EXPECT_DOUBLE_EQ(w[1], 2.0);
    EXPECT_DOUBLE_EQ(w[2], 4.0);
}

TEST(VoxelReadout, SaysVoxelWorldValueAndEachMaterialsProbability) {
    auto v = std::make_shared<Volume>(Dims{16, 16, 16}, 1);
    for (std::int64_t z = 0; z < 16; ++z)
        for (std::int64_t y = 0; y < 16; ++y)
            for (std::int64_t x = 0; x < 16; ++x) v->at(x, y, z) = x < 8 ? 10.0f : 200.0f;
    Engine engine(v, FeatureSpec::paper_scalar(), TrainingOptions{});
    EXPECT_EQ(voxel_readout(engine, {3, 4, 5}),
              "voxel 3,4,5  world 3.0,4.0,5.0 mm  value 10  material -");
    engine.paint(Stroke{.axis = 2, .center = {11, 8, 8}, .radius = 2, .paint = Paint::Material});
    engine.paint(Stroke{.axis = 2, .center = {4, 8, 8}, .radius = 2, .paint = Paint::Background});
    engine.start_training();
    ASSERT_TRUE(engine.wait_for_new_weights(0, std::chrono::seconds(30)));
    engine.pause_training();
    engine.refresh_weights();
    const std::string bright = voxel_readout(engine, {12, 8, 8});
    const std::string shown = "value 200  material ";
    const auto at = bright.find(shown);
    ASSERT_NE(at, std::string::npos) << bright;
    EXPECT_GT(std::stod(bright.substr(at + shown.size())), 0.5) << bright;  // painted material
}

}  // namespace
}  // namespace volpaint
