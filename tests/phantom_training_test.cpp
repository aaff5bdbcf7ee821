// Training on the head phantom: the paper's 11 inputs separate the brain, the value alone cannot
// (the phantom is built so that their value histograms overlap).
#include <gtest/gtest.h>

#include "common/classify/classify.h"
#include "common/features/normalisation.h"
#include "common/learning/network_trainer.h"
#include "common/volume/phantom.h"
#include "common/volume/segmentation_score.h"
#include "synthetic_samples.h"

namespace volpaint {

namespace {
// Paint every other voxel of the three central slices with the truth.
SampleSet paint_central_slices(const Phantom& p, const FeatureSpec& spec) {
    SampleSet s(spec.input_count());
    std::vector<float> row(spec.input_count());
    const Dims& d = p.volume.dims();
    for (int z = 0; z < d.z; ++z)
        for (int y = 0; y < d.y; ++y)
            for (int x = 0; x < d.x; ++x) {
                const bool central = x == d.x / 2 || y == d.y / 2 || z == d.z / 2;
                if (!central || (x + y + z) % 2) continue;
                extract_features(p.volume, spec, x, y, z, row);
                s.add(row, p.truth.at(x, y, z) != 0);
            }
    return s;
}

double phantom_dice(const Phantom& p, const FeatureSpec& spec) {
    NetworkTrainer t(spec, normalisation_from_volume(p.volume, spec), {});
    t.set_samples(paint_central_slices(p, spec));
    testing::train_steps(t, 3000);
    std::vector<float> prob(p.volume.dims().count());
    classify_volume(p.volume, spec, t.export_weights(), prob);
    return score_segmentation(prob, p.truth).dice;
}
}  // namespace

TEST(PhantomTraining, ElevenInputsSeparateTheBrainValueAloneCannot) {
    const Phantom p = make_head_phantom(40, 1);
    const FeatureSpec value_only{
        .channels = 1, .value = true, .gradient = false, .neighbours = 0, .position = false};
    const double value_dice = phantom_dice(p, value_only);
    const double paper_dice = phantom_dice(p, FeatureSpec::paper_scalar());
    RecordProperty("value_dice", std::to_string(value_dice));
    RecordProperty("paper_dice", std::to_string(paper_dice));
    EXPECT_LT(value_dice, 0.7);
    EXPECT_GT(paper_dice, 0.75);
    EXPECT_GT(paper_dice, value_dice + 0.1);
}

}  // namespace volpaint
