#pragma once
// A window of a volume too big to hold: the voxels of a box and `reach` more around it (cut by the
// grid's faces), read from a source in their stored type into a Volume placed in the source's
// grid (GridPlacement). Features, and so classification, of the box's voxels computed on the
// window equal those on the whole volume bit for bit: taps within `reach` find the voxels they
// would find there, taps past the grid's faces clamp at the same faces, and position inputs use
// grid coordinates. How slicers, painted samples and exports work on a source.
#include <cstdint>

#include "common/volume/voxel_source.h"

namespace volpaint {

// The box grown by `reach` voxels on every side, cut by `dims`.
VoxelBox grown_box(const VoxelBox& box, std::int64_t reach, Dims dims);

// The voxels of the plane normal to `axis` at `index`.
VoxelBox plane_box(Dims dims, int axis, std::int64_t index);

// Level 0's voxels of grown_box(box, reach) as a Volume placed in the source's grid.
Volume read_window(const VoxelSource& source, const VoxelBox& box, std::int64_t reach);

}  // namespace volpaint
