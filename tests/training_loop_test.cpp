#include "common/learning/training_loop.h"

#include <gtest/gtest.h>

#include "common/features/normalisation.h"
#include "synthetic_samples.h"

namespace volpaint {

namespace {
using namespace std::chrono_literals;
const FeatureSpec kPaper = FeatureSpec::paper_scalar();

struct TwoHalves {
    Volume volume = testing::make_volume(
        12, [](int x, int y, int) { return (x < 6 ? 10.0f : 40.0f) + (y < 6 ? 0.0f : 5.0f); });
    // Set A paints only the y < 6 half; B adds the rest.
    SampleSet a = testing::sample_lattice(volume, kPaper, truth, 1).filtered([](std::int32_t z) {
        return z < 6;
    });
    SampleSet all = testing::sample_lattice(volume, kPaper, truth, 1);
    static bool truth(int x, int, int) { return x >= 6; }
};

double loss_on(const WeightSet& w, const SampleSet& s) {
    double loss = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const float p = w.evaluate(s.row(i));
        loss += -std::log(std::max(s.labels[i] ? p : 1 - p, 1e-7f));
    }
    return loss / s.size();
}
// Waits for published versions until the loop has taken at least `steps` more steps: a loaded
// machine publishes its versions after fewer steps, so a version count alone says little.
bool train_at_least(const TrainingLoop& loop, std::int64_t steps) {
    const std::int64_t target = loop.status().steps + steps;
    for (int i = 0; i < 10000 && loop.status().steps < target; ++i) {
        const auto latest = loop.latest();
        if (!loop.wait_for_version(latest ? latest->version + 1 : 1, 10s)) return false;
    }
    return loop.status().steps >= target;
}
}  // namespace

TEST(NetworkTrainer, NewSamplesKeepTheWeights) {
    TwoHalves d;
    NetworkTrainer t(kPaper, normalisation_from_volume(d.volume, kPaper), {});
    t.set_samples(d.a);
    testing::train_steps(t, 200);
    const WeightSet before = t.export_weights();
    t.set_samples(d.all);
    WeightSet after = t.export_weights();
    after.box = before.box;  // the position box follows the paint; the weights stay
    EXPECT_EQ(after, before);
    EXPECT_LT(t.score().loss, 0.3);  // already good on the new samples: it resumes, not restarts
}

TEST(TrainingLoop, PublishesSnapshotsAndResumesAfterNewPaint) {
    TwoHalves d;
    TrainingLoop loop(kPaper, normalisation_from_volume(d.volume, kPaper), {}, 3, 1ms);
    EXPECT_EQ(loop.latest(), nullptr);
    loop.set_samples(d.a);
    loop.resume();
    ASSERT_TRUE(loop.wait_for_version(5, 10s));
    ASSERT_TRUE(train_at_least(loop, 2000));
    loop.pause();
    const auto first = loop.latest();
    ASSERT_NE(first, nullptr);
    EXPECT_EQ(first->material_id, 3u);
    EXPECT_TRUE(first->shape_ok());
    const auto steps = loop.status().steps;
    std::this_thread::sleep_for(20ms);
    EXPECT_EQ(loop.status().steps, steps) << "pause() did not stop training";
    EXPECT_EQ(loop.latest(), first) << "paused loop published";
    EXPECT_LT(loss_on(*first, d.a), 0.3);

    loop.set_samples(d.all);
    loop.resume();
    ASSERT_TRUE(loop.wait_for_version(first->version + 1, 10s));
    const auto next = loop.latest();
    // The first snapshot after new paint still knows set A: training resumed from the weights.
    EXPECT_LT(loss_on(*next, d.a), 0.4);
    ASSERT_TRUE(loop.wait_for_version(next->version + 20, 10s));
    ASSERT_TRUE(train_at_least(loop, 2000));
    loop.pause();
    EXPECT_LT(loss_on(*loop.latest(), d.all), 0.2);
    EXPECT_TRUE(loop.status().cannot_train_reason.empty());
}

TEST(TrainingLoop, ReportsWhyItCannotTrain) {
    TwoHalves d;
    TrainingLoop loop(kPaper, normalisation_from_volume(d.volume, kPaper), {});
    loop.set_samples(d.all.filtered([](std::int32_t) { return false; }));
    loop.resume();
    loop.pause();
    EXPECT_NE(loop.status().cannot_train_reason.find("no painted samples"), std::string::npos);
    EXPECT_FALSE(loop.status().running);
}

TEST(TrainingLoop, ReadersNeverSeeATornSnapshot) {
    TwoHalves d;
    TrainingLoop loop(kPaper, normalisation_from_volume(d.volume, kPaper), {}, 0, 0ms);
    loop.set_samples(d.all);
    loop.resume();
    std::uint64_t last = 0;
    for (int i = 0; i < 2000; ++i) {
        const auto w = loop.latest();
        if (!w) continue;
        ASSERT_TRUE(w->shape_ok());
        ASSERT_GE(w->version, last);
        last = w->version;
    }
}

}  // namespace volpaint
