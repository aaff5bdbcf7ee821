#include "common/learning/network.h"

#include <cmath>

#include <gtest/gtest.h>

#include "common/base/random.h"
#include "common/features/feature_spec_text.h"
#include "common/features/features.h"
#include "common/features/normalisation.h"
#include "common/learning/network_trainer.h"
#include "synthetic_samples.h"

namespace volpaint {

TEST(Network, BackpropagationMatchesFiniteDifferences) {
    Network net(5, 4, 7);
    SplitMix64 rng(3);
    for (auto& p : net.parameters()) p = rng.uniform(-1.5f, 1.5f);
    std::vector<float> x = {0.3f, -1.2f, 0.8f, 2.0f, -0.4f};
    for (float target : {0.0f, 1.0f}) {
        std::vector<float> grad(net.parameter_count(), 0.0f);
        net.accumulate_gradient(x, target, 1.0f, grad);
        for (std::size_t j = 0; j < net.parameter_count(); ++j) {
            // Central differences in double around the float parameter.
            const float saved = net.parameters()[j];
            const float h = 1e-2f;
            net.parameters()[j] = saved + h;
            const double up = cross_entropy_from_logit(net.logit(x), target);
            net.parameters()[j] = saved - h;
            const double down = cross_entropy_from_logit(net.logit(x), target);
            net.parameters()[j] = saved;
            const double numeric = (up - down) / (2.0 * h);
            EXPECT_NEAR(grad[j], numeric, 2e-3 + 2e-3 * std::abs(numeric))
                << "parameter " << j << " target " << target;
        }
    }
}

TEST(Network, GradientIsWeightedAndAccumulated) {
    Network net(3, 2, 1);
    std::vector<float> x = {1, 2, 3};
    std::vector<float> once(net.parameter_count()), twice(net.parameter_count());
    net.accumulate_gradient(x, 1.0f, 2.0f, once);
    net.accumulate_gradient(x, 1.0f, 1.0f, twice);
    net.accumulate_gradient(x, 1.0f, 1.0f, twice);
    for (std::size_t j = 0; j < once.size(); ++j) EXPECT_NEAR(once[j], twice[j], 1e-6);
}

TEST(Network, FoldedExportEqualsTheUnfoldedNetwork) {
    // CT-like units beside [0, 1] positions: the fold must carry both.
    Normalisation norm{{1000.0f, 40.0f, 0.5f}, {1.0f / 300.0f, 1.0f / 25.0f, 3.4f}};
    Network net(3, 6, 11);
    SplitMix64 rng(5);
    for (auto& p : net.parameters()) p = rng.uniform(-2.0f, 2.0f);
    const WeightSet ws = net.export_folded(norm, 4, 9);
    ASSERT_TRUE(ws.shape_ok());
    EXPECT_EQ(ws.material_id, 4u);
    EXPECT_EQ(ws.version, 9u);
    for (int k = 0; k < 200; ++k) {
        std::vector<float> raw = {rng.uniform(-1024, 3071), rng.uniform(0, 200), rng.unit()};
        std::vector<float> x(3);
        norm.apply(raw, x);
        EXPECT_NEAR(ws.evaluate(raw), net.probability(x), 1e-5);
    }
}

TEST(Network, SameSeedSameTraining) {
    using testing::make_volume;
    const auto v = make_volume(12, [](int x, int, int) { return x < 6 ? 10.0f : 50.0f; });
    const auto spec = FeatureSpec::paper_scalar();
    const auto samples = testing::sample_lattice(v, spec, [](int x, int, int) { return x >= 6; });
    auto run = [&](std::uint64_t seed) {
        TrainingOptions o;
        o.seed = seed;
        NetworkTrainer t(spec, normalisation_from_volume(v, spec), o);
        t.set_samples(samples);
        testing::train_steps(t, 50);
        return t.export_weights();
    };
    EXPECT_EQ(run(3), run(3));
    EXPECT_NE(run(3), run(4));
}

class BothOptimisers : public ::testing::TestWithParam<OptimiserKind> {};

TEST_P(BothOptimisers, LearnASphere) {
    const auto v = testing::make_volume(16, [](int x, int y, int z) {
        const float r2 = float((x - 8) * (x - 8) + (y - 8) * (y - 8) + (z - 8) * (z - 8));
        return r2 < 25 ? 120.0f : 60.0f;
    });
    const auto spec = FeatureSpec::paper_scalar();
    const auto samples =
        testing::sample_lattice(v, spec, [&](int x, int y, int z) { return v.at(x, y, z) > 100; });
    TrainingOptions o;
    o.optimiser = GetParam();
    o.learning_rate = GetParam() == OptimiserKind::Adam ? 0.01f : 0.1f;
    NetworkTrainer t(spec, normalisation_from_volume(v, spec), o);
    t.set_samples(samples);
    testing::train_steps(t, 400);
    EXPECT_LT(t.score().balanced_error, 0.02);
    EXPECT_LT(t.score().loss, 0.2);
    EXPECT_EQ(t.divergences(), 0);
}

INSTANTIATE_TEST_SUITE_P(Network, BothOptimisers,
                         ::testing::Values(OptimiserKind::SgdMomentum, OptimiserKind::Adam));

TEST(NetworkTrainer, ClassBalanceKeepsTheRareClass) {
    // 1 material sample in 50: an unweighted loss would call everything background.
    SampleSet s(1);
    for (int i = 0; i < 490; ++i) s.add(std::vector<float>{float(i % 49) / 49.0f}, false);
    for (int i = 0; i < 10; ++i) s.add(std::vector<float>{1.5f + 0.01f * i}, true);
    TrainingOptions o;
    NetworkTrainer t(1, normalisation_from_samples(s.features, 1), o);
    t.set_samples(s);
    testing::train_steps(t, 300);
    EXPECT_LT(t.score().balanced_error, 0.05);
}

namespace {

// Material: x in [18, 24); background: the rest of x in [4, 28), on a lattice of y and z. Off
// centre: a band centred on the volume starts training at a saddle point. The score on those
// samples after 1500 steps with options `o` and 16 hidden units (capacity is beside the point of
// the noise and jitter tests that use it).
SampleScore score_on_band(const Volume& v, const FeatureSpec& spec, TrainingOptions o) {
    SampleSet s(spec.input_count());
    std::vector<float> row(spec.input_count());
    for (int x = 4; x < 28; ++x)
        for (int y = 0; y < 32; y += 3)
            for (int z = 0; z < 32; z += 3) {
                extract_features(v, spec, x, y, z, row);
                s.add(row, x >= 18 && x < 24);
            }
    o.hidden = 16;
    NetworkTrainer t(spec, normalisation_from_volume(v, spec), o);
    t.set_samples(s);
    testing::train_steps(t, 1500);
    return t.score();
}

}  // namespace

// A band defined by position alone beside an uninformative value: heavy noise on the intensity
// inputs must leave it sharp, and the same noise on position must blur it.
// (On the corpus, noise on position blurs every position-defined structure by centimetres.)
TEST(NetworkTrainer, PositionNoiseIsItsOwnGroup) {
    const auto v = testing::make_volume(
        32, [](int x, int y, int z) { return float((x * 7 + y * 3 + z) % 5); });
    const FeatureSpec spec{
        .channels = 1, .value = true, .gradient = false, .neighbours = 0, .position = true};
    const auto score_with = [&](float position_noise) {
        return score_on_band(
            v, spec,
            {.input_noise = 2.0f, .position_noise = position_noise, .position_jitter = 0.0f});
    };
    // Sharp: at most one column of voxels beside the band on the wrong side, and confident.
    const SampleScore sharp = score_with(0.0f), blurred = score_with(2.0f);
    EXPECT_LT(sharp.balanced_error, 0.08);
    EXPECT_LT(sharp.loss, 0.25);
    EXPECT_GT(blurred.balanced_error, 0.12);
    EXPECT_GT(blurred.loss, 0.5);
}

// Jitter moves the painted voxel, every position input with it: with the band drawn by position
// and its encodings alone, a small jitter keeps it sharp and a jitter wider than the band blurs
// it.
TEST(NetworkTrainer, PositionJitterMovesEveryPositionInputTogether) {
    const auto v = testing::make_volume(32, [](int, int, int) { return 1.0f; });
    const FeatureSpec spec = parse_feature_spec("position,posenc3");
    const auto score_with = [&](float jitter) {
        return score_on_band(
            v, spec, {.input_noise = 0.0f, .position_noise = 0.0f, .position_jitter = jitter});
    };
    // 0.3 of the axis is about 9 voxels: wider than the 6-voxel band.
    const SampleScore sharp = score_with(0.005f), blurred = score_with(0.3f);
    EXPECT_LT(sharp.balanced_error, 0.08);
    EXPECT_GT(blurred.balanced_error, 0.12);
    EXPECT_GT(blurred.loss, sharp.loss + 0.2);
}

// A spec without plain position inputs cannot know the coordinate: jitter is off, not wrong.
TEST(NetworkTrainer, PositionJitterNeedsPlainPositionInputs) {
    const auto v = testing::make_volume(16, [](int x, int, int) { return float(x); });
    const FeatureSpec spec = parse_feature_spec("value,posenc2");
    SampleSet s(spec.input_count());
    std::vector<float> row(spec.input_count());
    for (int x = 0; x < 16; ++x) {
        extract_features(v, spec, x, 8, 8, row);
        s.add(row, x >= 8);
    }
    TrainingOptions o;
    o.input_noise = o.position_noise = 0.0f;
    NetworkTrainer plain(spec, normalisation_from_volume(v, spec), o);
    o.position_jitter = 0.5f;
    NetworkTrainer jittered(spec, normalisation_from_volume(v, spec), o);
    plain.set_samples(s);
    jittered.set_samples(s);
    testing::train_steps(plain, 200);
    testing::train_steps(jittered, 200);
    const auto a = plain.network().parameters(), b = jittered.network().parameters();
    EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end()));
}

// The exported position box is the painted samples' bounding box widened by the margin, within
// [0, 1]; off (negative margin) or without plain position inputs it clamps nothing.
TEST(NetworkTrainer, ThePositionBoxIsThePaintsBoundingBoxPlusTheMargin) {
    const auto v = testing::make_volume(21, [](int x, int, int) { return float(x); });
    const FeatureSpec spec = FeatureSpec::recommended_scalar();
    SampleSet s(spec.input_count());
    std::vector<float> row(spec.input_count());
    for (int x = 4; x <= 12; ++x) {  // positions 0.2 .. 0.6 along x, 0.5 along y, 0 .. 0.05 z
        extract_features(v, spec, x, 10, x % 2, row);
        s.add(row, x >= 8);
    }
    TrainingOptions o;
    o.position_box_margin = 0.1f;
    NetworkTrainer boxed(spec, normalisation_from_volume(v, spec), o);
    boxed.set_samples(s);
    const PositionBox b = boxed.export_weights().box;
    EXPECT_NEAR(b.lo[0], 0.1f, 1e-6);
    EXPECT_NEAR(b.hi[0], 0.7f, 1e-6);
    EXPECT_NEAR(b.lo[1], 0.4f, 1e-6);
    EXPECT_NEAR(b.hi[1], 0.6f, 1e-6);
    EXPECT_EQ(b.lo[2], 0.0f);  // the margin stops at the volume
    EXPECT_NEAR(b.hi[2], 0.15f, 1e-6);
    o.position_box_margin = -1;
    NetworkTrainer off(spec, normalisation_from_volume(v, spec), o);
    off.set_samples(s);
    EXPECT_EQ(off.export_weights().box, PositionBox{});
    FeatureSpec encodings_only = spec;
    encodings_only.position = false;
    SampleSet e(encodings_only.input_count());
    std::vector<float> erow(encodings_only.input_count());
    for (int x = 4; x <= 12; ++x) {
        extract_features(v, encodings_only, x, 10, 0, erow);
        e.add(erow, x >= 8);
    }
    o.position_box_margin = 0.1f;
    NetworkTrainer blind(encodings_only, normalisation_from_volume(v, encodings_only), o);
    blind.set_samples(e);
    EXPECT_EQ(blind.export_weights().box, PositionBox{});
}

}  // namespace volpaint
