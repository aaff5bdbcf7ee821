#pragma once
// Freezing a material: its network evaluated once at every voxel, on the CPU. Measured here the
// CPU path beats a GL bake pass on llvmpipe by an order of magnitude (see the README); on a real
// GPU a GL pass would win.
#include <memory>
#include <span>
#include <vector>

#include "common/feature_spec.h"
#include "common/volume.h"
#include "common/weight_set.h"

namespace volpaint {

// The plain reference path (extract_features + WeightSet::evaluate), split over z slabs on all
// hardware threads. Same signature as the core's fast classify_volume, which replaces it.
void classify_volume_reference(const Volume& volume, const FeatureSpec& spec,
                               const WeightSet& weights, std::span<float> out);

// The probability of a frozen material at every voxel (x fastest). Throws std::invalid_argument
// when the weights do not fit the spec.
std::shared_ptr<const std::vector<float>> bake_probability(const Volume& volume,
                                                           const FeatureSpec& spec,
                                                           const WeightSet& weights);

}  // namespace volpaint
