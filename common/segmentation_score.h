#pragma once
// How well a probability volume matches a ground-truth mask: the figures of the error-against-time
// tables (Dice of p >= 0.5, balanced error).
#include <cstdint>
#include <span>

#include "common/volume.h"

namespace volpaint {

struct SegmentationScore {
    double dice = 0;            // 2 TP / (2 TP + FP + FN); 1 when both are empty
    double balanced_error = 0;  // mean of the false-negative and false-positive rates
    std::int64_t true_positive = 0, false_positive = 0, false_negative = 0, true_negative = 0;
};

SegmentationScore score_segmentation(std::span<const float> probability, const LabelVolume& truth);
SegmentationScore score_segmentation(std::span<const std::uint8_t> probability_bytes,
                                     const LabelVolume& truth);

}  // namespace volpaint
