#include "common/features.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace volpaint {

Offset neighbour_offset(int k) {
    static constexpr Offset kUnit[] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                       {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    const int scale = 1 + k / 6;
    const Offset u = kUnit[k % 6];
    return {u.dx * scale, u.dy * scale, u.dz * scale};
}

void extract_features(const Volume& volume, const FeatureSpec& spec, std::int64_t x, std::int64_t y,
                      std::int64_t z, std::span<float> out) {
    if (out.size() < static_cast<std::size_t>(spec.input_count()))
        throw std::invalid_argument("extract_features: output span too small");
    const int channels = volume.channels();
    std::size_t n = 0;
    if (spec.value)
        for (int c = 0; c < channels; ++c) out[n++] = volume.at(x, y, z, c);
    if (spec.gradient && channels == 1) out[n++] = gradient_magnitude(volume, x, y, z);
    for (int k = 0; k < spec.neighbours; ++k) {
        const Offset o = neighbour_offset(k);
        for (int c = 0; c < channels; ++c)
            out[n++] = clamped_value(volume, x + o.dx, y + o.dy, z + o.dz, c);
    }
    if (spec.position) {
        const Dims& d = volume.dims();
        out[n++] = normalised_position(x, d.x);
        out[n++] = normalised_position(y, d.y);
        out[n++] = normalised_position(z, d.z);
    }
    if (spec.position_squared) {
        const Dims& d = volume.dims();
        for (const float p : {normalised_position(x, d.x), normalised_position(y, d.y),
                              normalised_position(z, d.z)}) {
            const float c = 2.0f * p - 1.0f;
            out[n++] = c * c;
        }
    }
}

}  // namespace volpaint
