#pragma once
// Raw feature values of single voxels, in FeatureSpec order: the plain reference that training
// samples come from and that every fast path (CPU classifier, shader) is tested against.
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

// The pieces extract_features is made of, for fast paths that gather features their own way.
// The value at (x, y, z) with each coordinate clamped into the volume.
float clamped_value(const Volume& volume, std::int64_t x, std::int64_t y, std::int64_t z, int c);
// Central-difference gradient magnitude of channel 0, in double (values near +-1e30 would
// overflow float).
float gradient_magnitude(const Volume& volume, std::int64_t x, std::int64_t y, std::int64_t z);
// Index i of n along an axis, scaled to [0, 1] (0 when n is 1).
float normalised_position(std::int64_t i, std::int64_t n);

// The axis offsets of neighbour k (0 <= k < 12), in FeatureSpec order.
struct Offset {
    int dx, dy, dz;
};
Offset neighbour_offset(int k);

}  // namespace volpaint
