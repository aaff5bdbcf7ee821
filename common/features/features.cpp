#include "common/features/features.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace volpaint {

Interval sine_range(double a, double b) {
    constexpr double kTurn = 6.28318530717958648, kQuarterTurn = kTurn / 4;
    constexpr float kSlack = 1e-5f;
    if (!(b - a < kTurn)) return {-1.0f, 1.0f};  // a whole period, or not finite
    double lo = std::min(std::sin(a), std::sin(b)), hi = std::max(std::sin(a), std::sin(b));
    // The first peak (pi / 2 + k turns) and trough (-pi / 2 + k turns) at or after a.
    const double peak = kQuarterTurn + kTurn * std::ceil((a - kQuarterTurn) / kTurn);
    const double trough = -kQuarterTurn + kTurn * std::ceil((a + kQuarterTurn) / kTurn);
    if (peak <= b) hi = 1.0;
    if (trough <= b) lo = -1.0;
    return {std::max(-1.0f, float(lo) - kSlack), std::min(1.0f, float(hi) + kSlack)};
}

void extract_features(const Volume& volume, std::span<const FeatureInput> inputs, std::int64_t x,
                      std::int64_t y, std::int64_t z, std::span<float> out,
                      const PositionBox& box) {
    if (out.size() < inputs.size())
        throw std::invalid_argument("extract_features: output span too small");
    for (std::size_t i = 0; i < inputs.size(); ++i)
        out[i] = input_value(volume, inputs[i], x, y, z, box);
}

void extract_features(const Volume& volume, const FeatureSpec& spec, std::int64_t x, std::int64_t y,
                      std::int64_t z, std::span<float> out) {
    const std::vector<FeatureInput> inputs = spec.inputs();
    extract_features(volume, inputs, x, y, z, out);
}

}  // namespace volpaint
