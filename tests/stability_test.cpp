// The stiff and extreme cases: each has a defined outcome, and a clear reason where training
// cannot proceed.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "common/features/normalisation.h"
#include "common/learning/network_trainer.h"
#include "synthetic_samples.h"

namespace volpaint {

namespace {
const FeatureSpec kPaper = FeatureSpec::paper_scalar();

NetworkTrainer trained(const Volume& v, const SampleSet& s, int steps, TrainingOptions o = {}) {
    NetworkTrainer t(kPaper, normalisation_from_volume(v, kPaper), o);
    t.set_samples(s);
    testing::train_steps(t, steps);
    return t;
}

bool finite_weights(const WeightSet& w) {
    for (const auto* v : {&w.w1, &w.b1, &w.w2})
        for (float x : *v)
            if (!std::isfinite(x)) return false;
    return std::isfinite(w.b2);
}

// Fraction of voxels where the exported raw-unit net disagrees with truth.
double volume_error(const Volume& v, const WeightSet& w,
                    const std::function<bool(int, int, int)>& truth) {
    std::vector<float> raw(kPaper.input_count());
    const Dims& d = v.dims();
    double wrong = 0;
    for (int z = 0; z < d.z; ++z)
        for (int y = 0; y < d.y; ++y)
            for (int x = 0; x < d.x; ++x) {
                extract_features(v, kPaper, x, y, z, raw);
                const float p = w.evaluate(raw);
                EXPECT_TRUE(std::isfinite(p));
                wrong += (p >= 0.5f) != truth(x, y, z);
            }
    return wrong / double(d.count());
}
}  // namespace

TEST(Stability, SigmoidAndCrossEntropyAreFiniteEverywhere) {
    for (float x :
         {-1e30f, -1e4f, -100.0f, -88.0f, 0.0f, 88.0f, 100.0f, 1e4f, 1e30f,
          std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()}) {
        const float s = stable_sigmoid(x);
        EXPECT_TRUE(s >= 0 && s <= 1) << x;
        EXPECT_TRUE(std::isfinite(s * (1 - s))) << x;
        EXPECT_TRUE(
            std::isfinite(cross_entropy_from_logit(std::fmax(std::fmin(x, 1e30f), -1e30f), 1)));
    }
    EXPECT_EQ(stable_sigmoid(1e4f), 1.0f);
    EXPECT_LT(stable_sigmoid(-1e4f), 1e-37f);
    EXPECT_EQ(stable_sigmoid(std::nanf("")), 0.5f);
    EXPECT_NEAR(cross_entropy_from_logit(-1e4, 1), 1e4, 1e-6);
    EXPECT_NEAR(cross_entropy_from_logit(1e4, 1), 0, 1e-12);
}

TEST(Stability, HugeWeightsGiveFiniteGradients) {
    Network net(2, 3, 1);
    for (auto& p : net.parameters()) p = 1e4f;
    std::vector<float> grad(net.parameter_count());
    const double loss = net.accumulate_gradient(std::vector<float>{1e3f, -1e3f}, 0.0f, 1.0f, grad);
    EXPECT_TRUE(std::isfinite(loss));
    for (float g : grad) EXPECT_TRUE(std::isfinite(g));
}

TEST(Stability, LearningRateThousandTimesTooLargeRecovers) {
    const auto v = testing::make_volume(12, [](int x, int, int) { return x < 6 ? 20.0f : 80.0f; });
    auto truth = [](int x, int, int) { return x >= 6; };
    const auto s = testing::sample_lattice(v, kPaper, truth);
    for (auto kind : {OptimiserKind::Adam, OptimiserKind::SgdMomentum}) {
        TrainingOptions o;
        o.optimiser = kind;
        o.learning_rate = kind == OptimiserKind::Adam ? 10.0f : 100.0f;
        const NetworkTrainer t = trained(v, s, 600, o);
        EXPECT_GT(t.divergences(), 0) << to_string(kind);
        EXPECT_LT(t.learning_rate(), o.learning_rate);
        EXPECT_TRUE(finite_weights(t.export_weights()));
        EXPECT_LT(t.score().balanced_error, 0.05) << to_string(kind);
    }
}

TEST(Stability, ConstantVolumeTrainsToTheClassPrior) {
    // Zero variance: no feature separates the paint, so the balanced answer is 0.5 everywhere.
    const auto v = testing::make_volume(8, [](int, int, int) { return 42.0f; });
    const FeatureSpec spec{
        .channels = 1, .value = true, .gradient = true, .neighbours = 6, .position = false};
    const auto s = testing::sample_lattice(
        v, spec, [](int x, int, int) { return x >= 4; }, 1);
    NetworkTrainer t(spec, normalisation_from_volume(v, spec), {});
    t.set_samples(s);
    testing::train_steps(t, 200);
    EXPECT_TRUE(finite_weights(t.export_weights()));
    EXPECT_NEAR(t.score().loss, std::log(2.0), 1e-3);
    std::vector<float> raw(spec.input_count());
    extract_features(v, spec, 1, 1, 1, raw);
    EXPECT_NEAR(t.export_weights().evaluate(raw), 0.5f, 0.01f);
}

TEST(Stability, OnePaintedVoxelOrOneClassCannotTrain) {
    const auto v = testing::make_volume(6, [](int x, int, int) { return float(x); });
    NetworkTrainer t(kPaper, normalisation_from_volume(v, kPaper), {});
    EXPECT_NE(t.cannot_train_reason().find("no painted samples"), std::string::npos);
    SampleSet one(kPaper.input_count());
    std::vector<float> raw(kPaper.input_count());
    extract_features(v, kPaper, 2, 2, 2, raw);
    one.add(raw, true);
    t.set_samples(one);
    EXPECT_NE(t.cannot_train_reason().find("no background samples"), std::string::npos);
    try {
        t.step();
        FAIL() << "step() trained on one class";
    } catch (const std::logic_error& e) {
        EXPECT_NE(std::string(e.what()).find("paint some background"), std::string::npos);
    }
    SampleSet only_background(kPaper.input_count());
    only_background.add(raw, false);
    only_background.add(raw, false);
    t.set_samples(only_background);
    EXPECT_NE(t.cannot_train_reason().find("no material samples"), std::string::npos);
    // One voxel of each class is enough to train on.
    extract_features(v, kPaper, 5, 2, 2, raw);
    one.add(raw, false);
    t.set_samples(one);
    ASSERT_TRUE(t.ready());
    testing::train_steps(t, 200);
    EXPECT_EQ(t.score().error, 0.0);
}

TEST(Stability, OneVoxelThickVolume) {
    const Dims d{1, 16, 16};
    const auto v = testing::make_volume(
        0, [](int, int y, int) { return y < 8 ? 5.0f : 9.0f; }, d);
    auto truth = [](int, int y, int) { return y >= 8; };
    const NetworkTrainer t = trained(v, testing::sample_lattice(v, kPaper, truth, 1), 300);
    EXPECT_LT(volume_error(v, t.export_weights(), truth), 0.02);
}

TEST(Stability, ValuesOfPlusMinus1e30) {
    SplitMix64 rng(2);
    const auto v = testing::make_volume(
        12, [&](int x, int, int) { return (x < 6 ? -1e30f : 1e30f) * (1.0f + 0.1f * rng.unit()); });
    auto truth = [](int x, int, int) { return x >= 6; };
    const NetworkTrainer t = trained(v, testing::sample_lattice(v, kPaper, truth), 300);
    ASSERT_TRUE(finite_weights(t.export_weights()));
    EXPECT_LT(volume_error(v, t.export_weights(), truth), 0.02);
}

TEST(Stability, Int16Extremes) {
    const auto v = testing::make_volume(
        12, [](int x, int y, int) { return x < 6 ? -32768.0f : (y % 2 ? 32767.0f : 32000.0f); });
    auto truth = [](int x, int, int) { return x >= 6; };
    const NetworkTrainer t = trained(v, testing::sample_lattice(v, kPaper, truth), 300);
    EXPECT_LT(volume_error(v, t.export_weights(), truth), 0.02);
}

TEST(Stability, NanVoxelsTrainAndClassifyFinite) {
    auto v = testing::make_volume(12, [](int x, int, int) { return x < 6 ? 10.0f : 30.0f; });
    for (int i = 0; i < 12; ++i) v.at(i, i, (i * 5) % 12) = std::nanf("");
    auto truth = [](int x, int, int) { return x >= 6; };
    const NetworkTrainer t = trained(v, testing::sample_lattice(v, kPaper, truth), 300);
    ASSERT_TRUE(finite_weights(t.export_weights()));
    EXPECT_LT(t.score().balanced_error, 0.1);
    std::vector<float> raw(kPaper.input_count());
    extract_features(v, kPaper, 3, 3, 3, raw);  // a NaN voxel
    EXPECT_TRUE(std::isfinite(t.export_weights().evaluate(raw)));
}

TEST(Stability, WildlyDifferentScales) {
    // CT values in thousands carry nothing; the answer is in position, a number in [0, 1].
    SplitMix64 rng(9);
    const auto v =
        testing::make_volume(14, [&](int, int, int) { return 1000.0f + 2000.0f * rng.unit(); });
    auto truth = [](int, int, int z) { return z >= 7; };
    const NetworkTrainer t = trained(v, testing::sample_lattice(v, kPaper, truth, 1), 800);
    EXPECT_LT(volume_error(v, t.export_weights(), truth), 0.03);
}

}  // namespace volpaint
