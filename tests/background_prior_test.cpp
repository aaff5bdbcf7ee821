// The background prior: voxels whose value lies far from every value the material was painted on
// train as not material; those near it never do, and the paint always outweighs it.
#include "common/paint/background_prior.h"

#include <gtest/gtest.h>

#include "common/paint/paint_layer.h"
#include "trainer/engine/engine.h"

namespace volpaint {
namespace {

constexpr float kAir = 0, kTissue = 100;

// x < 12 is air, the rest tissue, with a little structure so the display window is not empty.
Volume half_air_half_tissue() {
    Volume v(Dims{24, 24, 24}, 1);
    for (std::int64_t z = 0; z < 24; ++z)
        for (std::int64_t y = 0; y < 24; ++y)
            for (std::int64_t x = 0; x < 24; ++x)
                v.at(x, y, z) = x < 12 ? kAir : kTissue + float((x + y + z) % 3);
    return v;
}

SampleSet painted_on(const Volume& v, std::array<std::int64_t, 3> material_at) {
    PaintLayer paint(v.dims());
    paint.apply(Stroke{.axis = 2, .center = material_at, .radius = 3, .paint = Paint::Material}, 0);
    return extract_samples(v, FeatureSpec::paper_scalar(), paint);
}

TEST(BackgroundPrior, AddsFarValuesAsNotMaterialAndNothingNearThePaintedOnes) {
    const Volume v = half_air_half_tissue();
    const SampleSet painted = painted_on(v, {18, 12, 12});  // tissue only
    const BackgroundPrior prior(v, FeatureSpec::paper_scalar(), 0.1f, 100.0f);
    const SampleSet all = prior.with_prior(painted);
    ASSERT_GT(all.size(), painted.size());
    const std::size_t added = all.size() - painted.size();
    // Half the volume is air: about half the 4096 + 1024 drawn voxels, and none of the tissue.
    EXPECT_GT(added, 2000u);
    EXPECT_LT(added, 3100u);
    for (std::size_t i = painted.size(); i < all.size(); ++i) {
        EXPECT_EQ(all.labels[i], 0);
        EXPECT_EQ(all.groups[i], BackgroundPrior::kPriorGroup);
        EXPECT_EQ(all.row(i)[0], kAir);  // input 0 is the voxel's own value
    }
    EXPECT_EQ(prior.added(painted), added);
}

TEST(BackgroundPrior, NeverOutweighsThePaint) {
    const Volume v = half_air_half_tissue();
    const SampleSet painted = painted_on(v, {18, 12, 12});
    const BackgroundPrior prior(v, FeatureSpec::paper_scalar(), 0.1f, 0.25f);
    // A quarter from the even draw, a third of that from the boundary.
    EXPECT_LE(prior.added(painted), painted.size() / 4 + painted.size() / 12);
    EXPECT_GT(prior.added(painted), 0u);
}

// The box's corners, where position inputs are at their extremes, are drawn too.
TEST(BackgroundPrior, DrawsTheBoxsFacesEdgesAndCorners) {
    const Volume v = half_air_half_tissue();
    const SampleSet painted = painted_on(v, {18, 12, 12});
    const std::vector<FeatureInput> inputs = FeatureSpec::paper_scalar().inputs();
    std::array<int, 3> position{-1, -1, -1};
    for (std::size_t i = 0; i < inputs.size(); ++i)
        if (inputs[i].kind == InputKind::Position) position[std::size_t(inputs[i].axis)] = int(i);
    ASSERT_GE(position[0], 0);
    const SampleSet all =
        BackgroundPrior(v, FeatureSpec::paper_scalar(), 0.1f, 100.0f).with_prior(painted);
    int corners = 0;
    for (std::size_t i = painted.size(); i < all.size(); ++i) {
        int extreme = 0;
        for (const int at : position) {
            const float p = all.row(i)[std::size_t(at)];
            if (p == 0.0f || p == 1.0f) ++extreme;
        }
        if (extreme == 3) ++corners;
    }
    // 1024 boundary voxels, one in seven snapped on all three axes, half of them in the air.
    EXPECT_GT(corners, 30);
}

TEST(BackgroundPrior, SaysNothingWhereThePaintCoversEveryValueOrWhereOff) {
    const Volume v = half_air_half_tissue();
    PaintLayer paint(v.dims());
    paint.apply(Stroke{.axis = 2, .center = {12, 12, 12}, .radius = 4, .paint = Paint::Material},
                0);  // across the air / tissue border: both values are material
    const SampleSet both = extract_samples(v, FeatureSpec::paper_scalar(), paint);
    EXPECT_EQ(BackgroundPrior(v, FeatureSpec::paper_scalar(), 0.1f, 100.0f).added(both), 0u);

    const SampleSet tissue = painted_on(v, {18, 12, 12});
    EXPECT_EQ(BackgroundPrior(v, FeatureSpec::paper_scalar(), -1.0f, 100.0f).added(tissue), 0u);
    SampleSet background_only(tissue.inputs);
    for (std::size_t i = 0; i < tissue.size(); ++i) background_only.add(tissue.row(i), false);
    EXPECT_EQ(BackgroundPrior(v, FeatureSpec::paper_scalar(), 0.1f, 100.0f).added(background_only),
              0u);
}

TEST(BackgroundPrior, TheSameVolumeDrawsTheSamePool) {
    const Volume v = half_air_half_tissue();
    const SampleSet painted = painted_on(v, {18, 12, 12});
    const SampleSet a =
        BackgroundPrior(v, FeatureSpec::paper_scalar(), 0.1f, 1.0f).with_prior(painted);
    const SampleSet b =
        BackgroundPrior(v, FeatureSpec::paper_scalar(), 0.1f, 1.0f).with_prior(painted);
    EXPECT_EQ(a.features, b.features);
}

TEST(BackgroundPrior, TheEngineTrainsOnThePaintAndThePrior) {
    auto volume = std::make_shared<const Volume>(half_air_half_tissue());
    TrainingOptions options;
    options.background_prior_share = 100.0f;
    Engine engine(volume, FeatureSpec::paper_scalar(), options);
    engine.paint(Stroke{.axis = 2, .center = {18, 12, 12}, .radius = 3, .paint = Paint::Material});
    const SampleSet samples = engine.live_samples();
    std::size_t prior = 0;
    for (std::size_t i = 0; i < samples.size(); ++i)
        if (samples.groups[i] == BackgroundPrior::kPriorGroup) ++prior;
    EXPECT_GT(prior, 1600u);

    options.background_prior_margin = -1.0f;
    Engine off(volume, FeatureSpec::paper_scalar(), options);
    off.paint(Stroke{.axis = 2, .center = {18, 12, 12}, .radius = 3, .paint = Paint::Material});
    EXPECT_EQ(off.live_samples().size(), samples.size() - prior);
}

}  // namespace
}  // namespace volpaint

namespace volpaint {
namespace {

TEST(BackgroundPrior, TheEngineSwitchesItOffAndOnWhileTraining) {
    auto volume = std::make_shared<const Volume>(half_air_half_tissue());
    Engine engine(volume, FeatureSpec::paper_scalar(), TrainingOptions{});
    engine.paint(Stroke{.axis = 2, .center = {18, 12, 12}, .radius = 3, .paint = Paint::Material});
    engine.pause_training();  // hands the samples over
    ASSERT_TRUE(engine.background_prior());
    const std::size_t painted = engine.painted_samples().size();
    EXPECT_GT(engine.prior_samples(), 0u);
    EXPECT_EQ(engine.status().samples, painted + engine.prior_samples());

    engine.set_background_prior(false);
    engine.pause_training();  // returns once the loop holds the new samples
    EXPECT_FALSE(engine.background_prior());
    EXPECT_EQ(engine.prior_samples(), 0u);
    EXPECT_EQ(engine.status().samples, painted);
    EXPECT_FALSE(engine.status().cannot_train_reason.empty());  // material paint alone

    engine.set_background_prior(true);
    engine.pause_training();
    EXPECT_GT(engine.prior_samples(), 0u);
    EXPECT_TRUE(engine.status().cannot_train_reason.empty());
}

}  // namespace
}  // namespace volpaint
