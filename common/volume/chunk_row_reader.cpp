#include "common/volume/chunk_row_reader.h"

#include <algorithm>
#include <cstring>

namespace volpaint {

namespace {

bool inside(const VoxelBox& box, const VoxelBox& row) {
    for (int a = 0; a < 3; ++a)
        if (box.lo[a] < row.lo[a] || box.hi[a] > row.hi[a]) return false;
    return !row.empty();
}

std::int64_t extent(const Dims& d, int axis) {
    return axis == 0 ? d.x : axis == 1 ? d.y : d.z;
}

}  // namespace

ChunkRowReader::ChunkRowReader(const VoxelSource& source, int level, int axis)
    : source_(source), level_(level), axis_(axis), voxel_(voxel_bytes(source.layout())) {}

void ChunkRowReader::read(const VoxelBox& box, std::span<std::byte> out) {
    if (box.empty()) return;
    if (!inside(box, row_)) {
        const Dims& dims = source_.layout().levels.at(static_cast<std::size_t>(level_)).dims;
        const std::int64_t length = box.hi[axis_] - box.lo[axis_];
        const auto box_bytes = static_cast<std::size_t>(box.count()) * voxel_;
        const auto boxes =
            static_cast<std::int64_t>(std::max<std::size_t>(1, kChunkRowBytes / box_bytes));
        row_ = box;
        row_.hi[axis_] = std::min(extent(dims, axis_), box.lo[axis_] + boxes * length);
        bytes_.resize(static_cast<std::size_t>(row_.count()) * voxel_);
        source_.read(level_, row_, bytes_);
    }
    const std::int64_t rx = row_.hi[0] - row_.lo[0], ry = row_.hi[1] - row_.lo[1];
    const auto run = static_cast<std::size_t>(box.hi[0] - box.lo[0]) * voxel_;
    std::byte* to = out.data();
    for (std::int64_t z = box.lo[2]; z < box.hi[2]; ++z)
        for (std::int64_t y = box.lo[1]; y < box.hi[1]; ++y, to += run) {
            const std::int64_t at =
                ((z - row_.lo[2]) * ry + (y - row_.lo[1])) * rx + (box.lo[0] - row_.lo[0]);
            std::memcpy(to, bytes_.data() + static_cast<std::size_t>(at) * voxel_, run);
        }
}

}  // namespace volpaint
