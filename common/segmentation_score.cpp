#include "common/segmentation_score.h"

#include <stdexcept>

namespace volpaint {

namespace {

template <typename T, typename Called>
SegmentationScore score(std::span<const T> p, const LabelVolume& truth, Called called) {
    if (p.size() != truth.data().size())
        throw std::invalid_argument("score_segmentation: " + std::to_string(p.size()) +
                                    " probabilities for " + std::to_string(truth.data().size()) +
                                    " voxels");
    SegmentationScore s;
    const auto& t = truth.data();
    for (std::size_t i = 0; i < p.size(); ++i) {
        const bool c = called(p[i]);
        const bool truth_here = t[i] != 0;
        s.true_positive += c && truth_here;
        s.false_positive += c && !truth_here;
        s.false_negative += !c && truth_here;
        s.true_negative += !c && !truth_here;
    }
    const double denominator = 2.0 * s.true_positive + s.false_positive + s.false_negative;
    s.dice = denominator > 0 ? 2.0 * s.true_positive / denominator : 1.0;
    const double positives = double(s.true_positive + s.false_negative);
    const double negatives = double(s.true_negative + s.false_positive);
    const double fnr = positives > 0 ? s.false_negative / positives : 0.0;
    const double fpr = negatives > 0 ? s.false_positive / negatives : 0.0;
    s.balanced_error = 0.5 * (fnr + fpr);
    return s;
}

}  // namespace

SegmentationScore score_segmentation(std::span<const float> probability, const LabelVolume& truth) {
    return score(probability, truth, [](float v) { return v >= 0.5f; });
}

SegmentationScore score_segmentation(std::span<const std::uint8_t> probability_bytes,
                                     const LabelVolume& truth) {
    return score(probability_bytes, truth, [](std::uint8_t v) { return v >= 128; });
}

}  // namespace volpaint
