#include "renderer/bake.h"

#include "common/classify/classify.h"

namespace volpaint {

std::shared_ptr<const std::vector<float>> bake_probability(const Volume& volume,
                                                           const FeatureSpec& spec,
                                                           const WeightSet& weights) {
    auto p = std::make_shared<std::vector<float>>(std::size_t(volume.dims().count()));
    classify_volume(volume, spec, weights, *p);
    return p;
}

}  // namespace volpaint
