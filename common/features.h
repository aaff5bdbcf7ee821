#pragma once
// Raw feature values of single voxels, in FeatureSpec order: the plain reference that training
// samples come from and that every fast path (CPU classifier, shader) is tested against.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>

#include "common/feature_spec.h"
#include "common/volume.h"

namespace volpaint {

// Writes spec.input_count() raw values for voxel (x, y, z) into out. Neighbour and gradient
// fetches clamp at the border. Gradient magnitude uses central differences divided by
// 2 * spacing along each axis (first channel only; scalar specs only).
void extract_features(const Volume& volume, const FeatureSpec& spec, std::int64_t x, std::int64_t y,
                      std::int64_t z, std::span<float> out);

// The pieces extract_features is made of, for fast paths that gather features their own way
// (inline: they sit in per-voxel loops).
// The value at (x, y, z) with each coordinate clamped into the volume.
inline float clamped_value(const Volume& v, std::int64_t x, std::int64_t y, std::int64_t z, int c) {
    const Dims& d = v.dims();
    return v.at(std::clamp<std::int64_t>(x, 0, d.x - 1), std::clamp<std::int64_t>(y, 0, d.y - 1),
                std::clamp<std::int64_t>(z, 0, d.z - 1), c);
}

// Central-difference gradient magnitude of channel 0, in double (values near +-1e30 would
// overflow float).
inline float gradient_magnitude(const Volume& v, std::int64_t x, std::int64_t y, std::int64_t z) {
    const Spacing& s = v.spacing();
    auto diff = [&](std::int64_t ax, std::int64_t ay, std::int64_t az, float h) {
        return (double(clamped_value(v, x + ax, y + ay, z + az, 0)) -
                double(clamped_value(v, x - ax, y - ay, z - az, 0))) /
               (2.0 * h);
    };
    const double gx = diff(1, 0, 0, s.x), gy = diff(0, 1, 0, s.y), gz = diff(0, 0, 1, s.z);
    return static_cast<float>(std::sqrt(gx * gx + gy * gy + gz * gz));
}

// Index i of n along an axis, scaled to [0, 1] (0 when n is 1).
inline float normalised_position(std::int64_t i, std::int64_t n) {
    return n > 1 ? static_cast<float>(i) / static_cast<float>(n - 1) : 0.0f;
}

// The axis offsets of neighbour k (0 <= k < 12), in FeatureSpec order.
struct Offset {
    int dx, dy, dz;
};
Offset neighbour_offset(int k);

}  // namespace volpaint
