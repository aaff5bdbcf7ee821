#pragma once
// The values (float, through the source's ValueMap) of a box of any source: what a consumer that
// computes on values rather than stored voxels (features, classification, statistics) reads.
// The same expression as the file decoder's (value_map.h), so the values equal load_volume's.
#include <span>

#include "common/volume/voxel_source.h"

namespace volpaint {

// out.size() == box.count() * channels: channel fastest, then x, y, z. Throws what the source's
// read throws, and std::invalid_argument for an output of the wrong size.
void read_values(const VoxelSource& source, int level, const VoxelBox& box, std::span<float> out);

}  // namespace volpaint
