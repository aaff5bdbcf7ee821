#pragma once
// Which slice to look at: per axis, the slice that holds the most of something (wrong voxels,
// suggestion score) among those that cut a bounding box.
#include <array>
#include <cstdint>
#include <functional>
#include <span>

#include "common/volume/volume.h"

namespace volpaint {

struct AxisRange {
    std::int64_t lo = 0, hi = -1;  // inclusive; empty when lo > hi
    bool empty() const { return lo > hi; }
};

// Per axis, the range of indices of voxels where `is_in(linear index)` holds.
std::array<AxisRange, 3> bounding_box(Dims dims, const std::function<bool(std::int64_t)>& is_in);

// Per axis, the index in `range` (the whole axis where it is empty) whose slice has the largest
// sum of `weight` (one per voxel, x fastest); ties go to the lower index.
std::array<std::int64_t, 3> heaviest_slices(Dims dims, std::span<const float> weight,
                                            const std::array<AxisRange, 3>& range);

}  // namespace volpaint
