#include "common/features/features.h"

#include <stdexcept>

namespace volpaint {

void extract_features(const Volume& volume, std::span<const FeatureInput> inputs, std::int64_t x,
                      std::int64_t y, std::int64_t z, std::span<float> out) {
    if (out.size() < inputs.size())
        throw std::invalid_argument("extract_features: output span too small");
    for (std::size_t i = 0; i < inputs.size(); ++i)
        out[i] = input_value(volume, inputs[i], x, y, z);
}

void extract_features(const Volume& volume, const FeatureSpec& spec, std::int64_t x, std::int64_t y,
                      std::int64_t z, std::span<float> out) {
    const std::vector<FeatureInput> inputs = spec.inputs();
    extract_features(volume, inputs, x, y, z, out);
}

}  // namespace volpaint
