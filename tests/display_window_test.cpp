// The grey window (common/volume/display_window.h): from percentiles, so a hot voxel does not
// black out the tissue; dragged as window and level; never part of what the network sees.
#include <gtest/gtest.h>

#include <random>

#include "common/volume/display_window.h"
#include "trainer/engine/engine.h"

namespace volpaint {
namespace {

// An int16 CT-like volume: tissue 0..100 HU-ish, air -1000 around it, one hot voxel at 3071.
std::shared_ptr<Volume> ct_like() {
    auto v = std::make_shared<Volume>(Dims{40, 40, 40}, 1);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> tissue(0.0f, 100.0f);
    for (std::int64_t z = 0; z < 40; ++z)
        for (std::int64_t y = 0; y < 40; ++y)
            for (std::int64_t x = 0; x < 40; ++x)
                v->at(x, y, z) = (x > 4 && x < 35 && y > 4 && y < 35) ? tissue(rng) : -1000.0f;
    v->at(20, 20, 20) = 3071.0f;
    v->source.datatype = DataType::Int16;
    return v;
}

TEST(DisplayWindow, OneHotVoxelDoesNotSetTheWindow) {
    const auto v = ct_like();
    const DisplayWindow w = auto_window(*v);
    EXPECT_EQ(v->value_range().second, 3071.0f);
    EXPECT_LE(w.hi, 101.0f);  // the 99.5th percentile is tissue, not the hot voxel
    EXPECT_EQ(w.lo, -1000.0f);
    // The min-max window would put all tissue within 3 % of its grey range; this one 9 %.
    EXPECT_GT(100.0f / w.width(), 3 * 100.0f / (3071.0f + 1000.0f));
}

TEST(DisplayWindow, AConstantVolumeStillGetsAWindow) {
    Volume v(Dims{8, 8, 8}, 1);
    std::fill(v.floats().begin(), v.floats().end(), 7.0f);
    const DisplayWindow w = auto_window(v);
    EXPECT_GT(w.width(), 0.0f);
    EXPECT_LE(w.lo, 7.0f);
    EXPECT_GE(w.hi, 7.0f);
}

TEST(DisplayWindow, DragRightWidensAndDragUpRaisesTheLevel) {
    const DisplayWindow w{0, 100};
    const DisplayWindow wider = dragged(w, 50, 0, 1000);
    EXPECT_NEAR(wider.width(), 200.0f, 1e-3);
    EXPECT_NEAR(wider.level(), 50.0f, 1e-3);
    const DisplayWindow higher = dragged(w, 0, -50, 1000);  // screen y grows downwards
    EXPECT_NEAR(higher.level(), 150.0f, 1e-3);
    EXPECT_NEAR(higher.width(), 100.0f, 1e-3);
    EXPECT_GT(dragged(w, -10000, 0, 1000).width(), 0.0f);  // never inverted or empty
}

TEST(DisplayWindow, TheEngineShowsThePercentilesAndTrainsOnTheRawValues) {
    const auto v = ct_like();
    Engine engine(v, FeatureSpec::paper_scalar(), TrainingOptions{});
    EXPECT_LE(engine.display_range().second, 101.0f);
    // What the network is given is the voxel values, whatever the display shows.
    Stroke in{.axis = 2, .radius = 3, .paint = Paint::Material};
    in.center = {20, 20, 20};
    engine.paint(in);
    const SampleSet samples = engine.live_samples();
    ASSERT_GT(samples.size(), 0u);
    float most = -1e9f;
    for (std::size_t i = 0; i < samples.size(); ++i)
        most = std::max(most, samples.row(i)[0]);  // the value input
    EXPECT_EQ(most, 3071.0f);
}

}  // namespace
}  // namespace volpaint
