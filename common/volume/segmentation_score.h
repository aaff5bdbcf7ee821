#pragma once
// How well a classified volume matches a ground-truth mask: Dice of (probability >= 0.5) and the
// balanced error (mean of the miss rate inside the truth and the false-alarm rate outside).
#include <span>

#include "common/volume/volume.h"

namespace volpaint {

struct SegmentationScore {
    double dice = 0;
    double balanced_error = 0;
    std::int64_t true_positive = 0, false_positive = 0, false_negative = 0, true_negative = 0;
};

// probabilities: one per voxel in Volume index order. Throws std::invalid_argument on a size
// mismatch.
SegmentationScore score_segmentation(std::span<const float> probabilities,
                                     const LabelVolume& truth);

}  // namespace volpaint
