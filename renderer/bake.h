#pragma once
// Freezing a material: its network evaluated once at every voxel, on the CPU with the core's
// vectorised classifier. Measured here the CPU path beats a GL bake pass on llvmpipe by an order
// of magnitude (about 0.03 s against 0.5 s for 256^3); on a real GPU a GL pass would win.
#include <memory>
#include <vector>

#include "common/features/feature_spec.h"
#include "common/learning/weight_set.h"
#include "common/volume/volume.h"

namespace volpaint {

// The probability of a frozen material at every voxel (x fastest). Throws std::invalid_argument
// when the weights do not fit the spec or the volume.
std::shared_ptr<const std::vector<float>> bake_probability(const Volume& volume,
                                                           const FeatureSpec& spec,
                                                           const WeightSet& weights);

}  // namespace volpaint
