#pragma once
// The newest weights of one material's network: a value, published by the trainer, carried by the
// wire, uploaded by the renderer. Normalisation is folded into layer 1, so inputs are raw feature
// values in the volume's own units (see FeatureSpec for their order).
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace volpaint {

// 1 / (1 + e^-x) without overflow for any finite x (and +-inf): the exponent is clamped, since
// beyond |x| = 88 the float result is 0 or 1 to the last bit anyway.
inline float stable_sigmoid(float x) {
    if (std::isnan(x)) return 0.5f;
    const float t = std::fmin(std::fmax(x, -88.0f), 88.0f);
    return 1.0f / (1.0f + std::exp(-t));
}

struct WeightSet {
    std::uint32_t material_id = 0;
    std::uint64_t version = 0;
    int inputs = 0;
    int hidden = 0;
    std::vector<float> w1;  // hidden x inputs, row-major: w1[h * inputs + i]
    std::vector<float> b1;  // hidden
    std::vector<float> w2;  // hidden
    float b2 = 0;

    bool shape_ok() const {
        return inputs > 0 && hidden > 0 && w1.size() == std::size_t(inputs) * hidden &&
               b1.size() == std::size_t(hidden) && w2.size() == std::size_t(hidden);
    }
    // Plain scalar reference evaluation: the probability of "material" for one input vector.
    float evaluate(std::span<const float> input) const {
        float out = b2;
        for (int h = 0; h < hidden; ++h) {
            float a = b1[h];
            for (int i = 0; i < inputs; ++i) a += w1[std::size_t(h) * inputs + i] * input[i];
            out += w2[h] * stable_sigmoid(a);
        }
        return stable_sigmoid(out);
    }
    bool operator==(const WeightSet&) const = default;
};

}  // namespace volpaint
