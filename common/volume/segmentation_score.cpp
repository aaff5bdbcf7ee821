#include "common/volume/segmentation_score.h"

#include <stdexcept>
#include <string>

namespace volpaint {

SegmentationScore score_segmentation(std::span<const float> probabilities,
                                     const LabelVolume& truth) {
    if (probabilities.size() != truth.data().size())
        throw std::invalid_argument("score_segmentation: " + std::to_string(probabilities.size()) +
                                    " probabilities for a mask of " +
                                    std::to_string(truth.data().size()) + " voxels");
    SegmentationScore s;
    const auto& t = truth.data();
    for (std::size_t i = 0; i < t.size(); ++i) {
        const bool predicted = probabilities[i] >= 0.5f, actual = t[i] != 0;
        s.true_positive += predicted && actual;
        s.false_positive += predicted && !actual;
        s.false_negative += !predicted && actual;
    }
    s.true_negative =
        static_cast<std::int64_t>(t.size()) - s.true_positive - s.false_positive - s.false_negative;
    const double denominator = 2.0 * s.true_positive + s.false_positive + s.false_negative;
    s.dice = denominator > 0 ? 2.0 * s.true_positive / denominator : 1.0;
    const double positives = double(s.true_positive + s.false_negative);
    const double negatives = double(s.true_negative + s.false_positive);
    const double miss = positives > 0 ? s.false_negative / positives : 0.0;
    const double false_alarm = negatives > 0 ? s.false_positive / negatives : 0.0;
    s.balanced_error = 0.5 * (miss + false_alarm);
    return s;
}

}  // namespace volpaint
