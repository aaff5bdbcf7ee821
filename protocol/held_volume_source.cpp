#include "protocol/held_volume_source.h"

#include <cstring>

#include "common/base/volume_error.h"

namespace volpaint::protocol {

HeldVolumeSource::HeldVolumeSource(std::shared_ptr<const Volume> volume)
    : volume_(std::move(volume)) {
    layout_.type = DataType::Float32;  // the values as the trainer holds them: no map to apply
    layout_.channels = volume_->channels();
    layout_.spacing = volume_->spacing();
    layout_.orientation = volume_->orientation;
    layout_.levels = {SourceLevel{volume_->dims(), {1, 1, 1}, {64, 64, 64}}};
}

std::string HeldVolumeSource::name() const {
    return volume_->source.path.empty() ? std::string("volume in memory") : volume_->source.path;
}

void HeldVolumeSource::read(int level, const VoxelBox& box, std::span<std::byte> out) const {
    const Dims& d = volume_->dims();
    const bool inside = level == 0 && box.lo[0] >= 0 && box.lo[1] >= 0 && box.lo[2] >= 0 &&
                        box.hi[0] <= d.x && box.hi[1] <= d.y && box.hi[2] <= d.z;
    const std::size_t voxel = voxel_bytes(layout_);
    if (!inside || box.empty() || out.size() != std::size_t(box.count()) * voxel)
        throw VolumeError(name(), "read of a box outside level 0 or into a buffer of another size");
    const std::size_t row = std::size_t(box.hi[0] - box.lo[0]) * voxel;
    std::byte* to = out.data();
    for (std::int64_t z = box.lo[2]; z < box.hi[2]; ++z)
        for (std::int64_t y = box.lo[1]; y < box.hi[1]; ++y, to += row)
            std::memcpy(to, &volume_->data()[volume_->index(box.lo[0], y, z)], row);
}

}  // namespace volpaint::protocol
