#pragma once
// Where a slice's pixels lie in the volume: the slice normal to `axis` at `index` has the two
// other axes in plane, the lower one (u) fastest, as classify_slice (classify.h) lays slices out.
#include <array>
#include <cstdint>

#include "common/volume/volume.h"

namespace volpaint {

// The voxel at in-plane coordinates (u, v) of slice `index` normal to `axis`.
std::array<std::int64_t, 3> slice_voxel(int axis, std::int64_t index, std::int64_t u,
                                        std::int64_t v);

// The in-plane size (u, v) of the slice normal to `axis`.
std::array<std::int64_t, 2> slice_size(Dims dims, int axis);

}  // namespace volpaint
