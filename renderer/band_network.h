#pragma once
// A hand-made network with known behaviour, for tests, benchmarks and demos without a trainer:
// probability ~1 where the mean of the value and its neighbours lies in [lo, hi], ~0 elsewhere.
// Hidden units past the first two carry small deterministic weights, so that the cost of a
// network of that size is real.
#include <cstdint>

#include "common/features/feature_spec.h"
#include "common/learning/weight_set.h"

namespace volpaint {

WeightSet make_band_network(const FeatureSpec& spec, float lo, float hi, int hidden,
                            std::uint32_t material_id = 1, std::uint64_t version = 1);

}  // namespace volpaint
