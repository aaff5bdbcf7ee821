#pragma once
// Whole-volume work done a slab of z planes at a time, in order on the calling thread, so that a
// 512^3 volume's working buffers stay at one slab: baking textures, exporting probabilities and
// labels. (parallel_slabs.h splits a range over threads instead.)
#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace volpaint {

// How many planes of `plane_voxels` voxels at `bytes_per_voxel` fit in `slab_bytes`; at least one.
inline std::int64_t planes_within(std::size_t slab_bytes, std::int64_t plane_voxels,
                                  std::size_t bytes_per_voxel) {
    const std::size_t plane_bytes = std::size_t(std::max<std::int64_t>(plane_voxels, 1)) *
                                    std::max<std::size_t>(bytes_per_voxel, 1);
    return std::max<std::int64_t>(1, std::int64_t(slab_bytes / plane_bytes));
}

// Calls f(first, last) for consecutive slabs of `planes` planes covering [0, n).
template <class F>
void for_each_plane_slab(std::int64_t n, std::int64_t planes, const F& f) {
    for (std::int64_t first = 0; first < n; first += planes) f(first, std::min(n, first + planes));
}

}  // namespace volpaint
