#pragma once
// A resolution pyramid made box by box: level k+1 is the mean of each 2x2x2 block of level k
// (at an odd edge, the mean of the voxels present), its dims ceil(d / 2), until every dim is at
// most kPyramidTop or a given number of levels. Integer means are rounded half up; float means are
// taken in double. No level is ever held whole: a box of level k+1 needs only its 2x2x2 box of
// level k.
#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "common/volume/voxel_source.h"

namespace volpaint {

inline constexpr std::int64_t kPyramidTop = 64;

// Level 0's dims, then each half of the one before, rounded up; `max_levels` 0: until every dim
// is at most kPyramidTop.
std::vector<Dims> pyramid_dims(const Dims& level0, int max_levels = 0);

// The box of the finer level whose 2x2x2 blocks make `coarse`, cut at the finer level's dims.
VoxelBox finer_box(const VoxelBox& coarse, const Dims& finer);

// The voxels of `coarse` from `finer`, the voxels of finer_box(coarse, finer_dims) in the
// VoxelSource order (channel fastest, then x, y, z) of `type` with `channels` channels.
void downsample(std::span<const std::byte> finer, const VoxelBox& coarse, const Dims& finer_dims,
                DataType type, int channels, std::span<std::byte> out);

// The same, reading the finer box from level `level` of `source`.
void downsample_from(const VoxelSource& source, int level, const VoxelBox& coarse,
                     std::span<std::byte> out);

}  // namespace volpaint
