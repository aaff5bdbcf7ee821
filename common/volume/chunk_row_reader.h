#pragma once
// A source's boxes read a row at a time: the first box asked for is widened along `axis` to as
// many boxes of its size as fit kChunkRowBytes (the whole level, for 64^3 uint16 chunks of
// anything under 8192 voxels across), read once, and that box and the ones after it along the row
// are copied from it. A file read with pread then costs one read per plane per row of chunks,
// where chunk by chunk it paid one per plane per chunk: the writers read level 0 so.
#include <cstddef>
#include <span>
#include <vector>

#include "common/volume/voxel_source.h"

namespace volpaint {

inline constexpr std::size_t kChunkRowBytes = std::size_t{64} << 20;

class ChunkRowReader {
  public:
    // `axis` (0 x, 1 y, 2 z): the one a writer's chunks follow each other along.
    ChunkRowReader(const VoxelSource& source, int level, int axis);
    // The voxels of `box` (VoxelSource::read's layout), from the row held or a new one.
    void read(const VoxelBox& box, std::span<std::byte> out);

  private:
    const VoxelSource& source_;
    int level_, axis_;
    std::size_t voxel_;
    VoxelBox row_{};
    std::vector<std::byte> bytes_;
};

}  // namespace volpaint
