#pragma once
// A VoxelSource whose finer levels arrive over time (a trainer's bricks, protocol/remote_source.h):
// levels from held_level() up are held whole and read at once; a finer box is read only once
// holds() says it is there. The bricked path asks holds() before each read, shows a brick that is
// not there yet at a coarser level that is, and tells want() what to fetch next, so a frame never
// waits on the network.
#include <cstdint>
#include <vector>

#include "common/volume/brick_grid.h"
#include "common/volume/voxel_source.h"

namespace volpaint {

class StreamedSource : public VoxelSource {
  public:
    // This level and every coarser one are held whole.
    virtual int held_level() const = 0;
    // Whether read(level, box) answers now, without the network. Never waits.
    virtual bool holds(int level, const VoxelBox& box) const = 0;
    // The bricks to fetch next, most urgent first; replaces the last list. Never waits.
    virtual void want(std::vector<BrickKey> bricks) const = 0;
    // Bricks come so far: when it changes, holds() may say yes to more boxes.
    virtual std::uint64_t arrivals() const = 0;
};

// The bricks of the level's grid that a read of `box` at `level` touches.
std::vector<BrickKey> bricks_under(const SourceLayout& layout, int level, const VoxelBox& box);

}  // namespace volpaint
