#pragma once
// A window of a volume too big to hold: the voxels of a box and `reach` more around it (cut by the
// grid's faces), read from a source in their stored type into a Volume placed in the source's
// grid (GridPlacement). Features, and so classification, of the box's voxels computed on the
// window equal those on the whole volume bit for bit: taps within `reach` find the voxels they
// would find there, taps past the grid's faces clamp at the same faces, and position inputs use
// grid coordinates. How slicers, painted samples and exports work on a source.
#include <array>
#include <cstdint>

#include "common/volume/voxel_source.h"

namespace volpaint {

// The box grown by `reach` voxels on every side, cut by `dims`.
VoxelBox grown_box(const VoxelBox& box, std::int64_t reach, Dims dims);

// The voxels of the plane normal to `axis` at `index`.
VoxelBox plane_box(Dims dims, int axis, std::int64_t index);

// Level 0's voxels of grown_box(box, reach) as a Volume placed in the source's grid.
Volume read_window(const VoxelSource& source, const VoxelBox& box, std::int64_t reach);

// A whole level of the source in its stored type, its spacing scaled by the level's factor: an
// overview of a volume too big to hold. Not placed in the grid (its voxels are coarser).
Volume read_level(const VoxelSource& source, int level);

// Every `step`-th voxel of level 0 along each axis (from step / 2), read one plane at a time:
// an overview of a source that has no coarser level, where means would need every voxel read.
Volume sample_level0(const VoxelSource& source, std::array<int, 3> step);

}  // namespace volpaint
