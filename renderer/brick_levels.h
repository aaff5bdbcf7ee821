#pragma once
// Values of boxes at a resolution level, read from a VoxelSource: from the source's own level
// where it has one, else the pyramid's 2x2x2 means (common/volume/pyramid.h: rounded as the
// stored type rounds, the same voxels a BigDataViewer file written by volpaint holds) of the
// level above, down from the finest level the source has. The renderer's coarse bricks come from
// here.
#include <cstdint>
#include <vector>

#include "common/volume/voxel_source.h"

namespace volpaint {

// Level k's grid: the source's own, else half the level above, rounded up (pyramid_dims).
Dims level_dims(const SourceLayout& layout, int level);

// Values (stored -> value through the layout's ValueMap), channel fastest, then x, y, z.
std::vector<float> read_values(const VoxelSource& source, int level, const VoxelBox& box);

// A whole level as a Volume (the spacing scaled by 2^k): what a coarse brick is classified on.
Volume read_level_volume(const VoxelSource& source, int level);

}  // namespace volpaint
