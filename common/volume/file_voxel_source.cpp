#include "common/volume/file_voxel_source.h"

#include <algorithm>
#include <limits>

#include "common/base/volume_error.h"
#include "common/volume/file_axes.h"
#include "common/volume/read_checks.h"
#include "common/volume/volume_limits.h"

namespace volpaint {

FileVoxelSource::FileVoxelSource(const VoxelFileLayout& file, bool keep_file_axes,
                                 FileAccess access)
    : name_(file.name), offset_(file.offset), swapped_(file.swapped) {
    if (!is_source_type(file.type))
        throw VolumeError(file.name, to_string(file.type) + " voxels cannot be read in pieces");
    layout_.type = file.type;
    layout_.channels = file.channels;
    layout_.map = file.type == DataType::RGB24 ? ValueMap{} : file.map;
    const std::uint64_t bytes =
        checked_stored_bytes(file.dims, file.channels, element_bytes(file.type),
                             std::numeric_limits<std::uint64_t>::max(), file.name);
    file_ = open_stored_file(file.data_file, file.offset + bytes,
                             "the " + std::to_string(bytes) + " bytes of voxels at offset " +
                                 std::to_string(file.offset) + " that " + file.name + " declares",
                             access);
    const FileAxes axes = file_axes(file, keep_file_axes);
    base_ = axes.base;
    step_ = axes.step;
    layout_.spacing = axes.spacing;
    layout_.orientation = axes.orientation;
    const Dims dims = axes.dims;
    layout_.levels = {SourceLevel{.dims = dims, .factor = {1, 1, 1}, .chunk = {64, 64, 64}}};
}

void FileVoxelSource::read(int level, const VoxelBox& box, std::span<std::byte> out) const {
    check_read(layout_, level, box, out.size(), name_);
    if (box.empty()) return;
    const std::size_t voxel = voxel_bytes(layout_);
    const auto row_voxels = static_cast<std::size_t>(box.hi[0] - box.lo[0]);
    const auto rows = static_cast<std::size_t>(box.hi[1] - box.lo[1]);
    const std::size_t row_bytes = row_voxels * voxel;
    const auto at = [&](std::int64_t y, std::int64_t z) {
        const std::int64_t first = base_ + box.lo[0] * step_[0] + y * step_[1] + z * step_[2];
        return offset_ + static_cast<std::uint64_t>(first) * voxel;
    };
    const auto voxel_step = static_cast<std::int64_t>(voxel);
    std::byte* to = out.data();
    for (std::int64_t z = box.lo[2]; z < box.hi[2]; ++z, to += rows * row_bytes) {
        if (step_[0] == 1) {
            // Rows run forward in the file: one gather of whole rows per plane, which pread
            // reads as one span.
            file_->gather(at(box.lo[1], z), step_[1] * voxel_step, rows, row_bytes, to);
        } else {
            for (std::size_t r = 0; r < rows; ++r)
                file_->gather(at(box.lo[1] + static_cast<std::int64_t>(r), z),
                              step_[0] * voxel_step, row_voxels, voxel, to + r * row_bytes);
        }
        if (swapped_) swap_elements({to, rows * row_bytes}, element_bytes(layout_.type));
    }
}

}  // namespace volpaint
