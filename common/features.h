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

// The axis offsets of neighbour k (0 <= k < 12), in FeatureSpec order.
struct Offset {
    int dx, dy, dz;
};
Offset neighbour_offset(int k);

}  // namespace volpaint
