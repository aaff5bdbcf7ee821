#pragma once
// The checks every source makes of a read before it touches a byte: the level exists, the box
// lies inside it, the output holds exactly its voxels. A box may come from a peer over the wire;
// a mapped file read outside its bounds would be a crash, not an error.
#include <cstddef>
#include <string>

#include "common/volume/voxel_source.h"

namespace volpaint {

// Throws std::out_of_range naming `source_name`, the level and the box.
void check_box(const SourceLayout& layout, int level, const VoxelBox& box,
               const std::string& source_name);

// check_box, and std::invalid_argument for an output of the wrong size.
void check_read(const SourceLayout& layout, int level, const VoxelBox& box, std::size_t out_bytes,
                const std::string& source_name);

}  // namespace volpaint
