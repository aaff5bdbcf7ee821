#pragma once
// Connected regions of a 2-D mask on one slice, and where a disk lands inside each: what a user
// looking at a classified slice picks as "the big wrong patch there".
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "common/volume/volume.h"

namespace volpaint {

// A yes/no picture of one slice in the slice_size / slice_voxel layout (u fastest).
struct SliceMask {
    std::int64_t width = 0, height = 0;
    std::vector<std::uint8_t> on;  // width * height
};

// The mask of slice `index` normal to `axis` of a grid of `dims`: on where `is_on(linear voxel
// index)` holds.
SliceMask mask_of_slice(Dims dims, int axis, std::int64_t index,
                        const std::function<bool(std::int64_t)>& is_on);

// The values of slice `index` normal to `axis` of a per-voxel array (x fastest), same layout.
std::vector<float> values_of_slice(std::span<const float> values, Dims dims, int axis,
                                   std::int64_t index);

struct SliceRegion {
    std::int64_t pixels = 0;
    double weight = 0;          // the sum of the pixels' weights (their count without weights)
    std::int64_t u = 0, v = 0;  // the pixel farthest from the region's border: a disk's centre
    float depth = 0;            // its distance to the border (the slice's edge counts), pixels
};

// The 4-connected regions of `mask`, heaviest first (ties: more pixels, then the earlier first
// pixel), each with its deepest pixel. `weight`, when given, holds one value per pixel.
std::vector<SliceRegion> connected_regions(const SliceMask& mask,
                                           std::span<const float> weight = {});

}  // namespace volpaint
