#include <vector>

#include "common/classify/classify.h"
#include "common/classify/plan.h"
#include "common/features/features.h"

namespace volpaint {

void classify_volume_reference(const Volume& volume, const FeatureSpec& spec,
                               const WeightSet& weights, std::span<float> out) {
    detail::check_classify_inputs(volume, spec, weights, out.size(),
                                  static_cast<std::size_t>(volume.dims().count()));
    const Dims& d = volume.dims();
    const std::vector<FeatureInput> inputs = spec.inputs();
    std::vector<float> raw(inputs.size());
    std::size_t i = 0;
    for (std::int64_t z = 0; z < d.z; ++z)
        for (std::int64_t y = 0; y < d.y; ++y)
            for (std::int64_t x = 0; x < d.x; ++x, ++i) {
                extract_features(volume, inputs, x, y, z, raw, weights.box);
                out[i] = weights.evaluate(raw);
            }
}

}  // namespace volpaint
