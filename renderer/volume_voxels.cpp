#include "renderer/volume_voxels.h"

#include <cstring>
#include <stdexcept>

namespace volpaint {

VolumeVoxels::VolumeVoxels(std::shared_ptr<const Volume> volume) : volume_(std::move(volume)) {
    layout_.type = DataType::Float32;
    layout_.channels = volume_->channels();
    layout_.spacing = volume_->spacing();
    layout_.orientation = volume_->orientation;
    layout_.levels = {SourceLevel{volume_->dims()}};
}

void VolumeVoxels::read(int level, const VoxelBox& box, std::span<std::byte> out) const {
    const Dims& d = volume_->dims();
    if (level != 0 || box.lo[0] < 0 || box.lo[1] < 0 || box.lo[2] < 0 || box.hi[0] > d.x ||
        box.hi[1] > d.y || box.hi[2] > d.z)
        throw std::out_of_range(name() + ": box outside level 0 of " + to_string(d));
    const std::size_t row = std::size_t(box.hi[0] - box.lo[0]) * layout_.channels * sizeof(float);
    if (out.size() != std::size_t(box.count()) * voxel_bytes(layout_))
        throw std::invalid_argument(name() + ": output does not hold the box");
    std::byte* at = out.data();
    for (std::int64_t z = box.lo[2]; z < box.hi[2]; ++z)
        for (std::int64_t y = box.lo[1]; y < box.hi[1]; ++y, at += row)
            std::memcpy(at, &volume_->data()[volume_->index(box.lo[0], y, z)], row);
}

}  // namespace volpaint
