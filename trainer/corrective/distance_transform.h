#pragma once
// Exact squared Euclidean distance transforms (Felzenszwalb and Huttenlocher's separable lower
// envelope of parabolas), in voxel units: where a disk can land inside a region, and how far a
// voxel lies from any paint. Linear in the voxels, one pass per axis.
#include <cstdint>
#include <span>
#include <vector>

#include "common/volume/volume.h"

namespace volpaint {

// For every voxel of a grid of `dims` (x fastest; a 2-D grid has z = 1), the squared distance to
// the nearest voxel whose `seed` is non-zero; voxels outside the grid are not seeds unless
// `outside_is_seed` (then a voxel by the edge is at distance 1 from it). Without any seed, every
// distance is a large finite value.
std::vector<float> squared_distance_to(std::span<const std::uint8_t> seed, Dims dims,
                                       bool outside_is_seed = false);

}  // namespace volpaint
