#include "common/volume/in_memory_source.h"

#include <cstring>

#include "common/volume/read_checks.h"

namespace volpaint {

namespace {

// The volume's voxels as a source presents them: in the type and with the map the volume keeps.
SourceLayout layout_of(const Volume& v) {
    SourceLayout layout;
    layout.type = v.stored_type();
    layout.channels = v.channels();
    layout.spacing = v.spacing();
    layout.orientation = v.orientation;
    layout.map = v.value_map();
    layout.levels = {SourceLevel{.dims = v.dims(), .factor = {1, 1, 1}, .chunk = {64, 64, 64}}};
    return layout;
}

const std::byte* voxel_bytes_at(const Volume& v, std::int64_t x, std::int64_t y, std::int64_t z) {
    return v.stored().data() + v.index(x, y, z) * v.value_bytes();
}

}  // namespace

InMemorySource::InMemorySource(std::shared_ptr<const Volume> volume)
    : volume_(std::move(volume)), layout_(layout_of(*volume_)) {}

void InMemorySource::read(int level, const VoxelBox& box, std::span<std::byte> out) const {
    check_read(layout_, level, box, out.size(), name());
    if (box.empty()) return;
    const std::size_t row = static_cast<std::size_t>(box.hi[0] - box.lo[0]) * voxel_bytes(layout_);
    std::byte* to = out.data();
    for (std::int64_t z = box.lo[2]; z < box.hi[2]; ++z)
        for (std::int64_t y = box.lo[1]; y < box.hi[1]; ++y, to += row)
            std::memcpy(to, voxel_bytes_at(*volume_, box.lo[0], y, z), row);
}

std::string InMemorySource::name() const {
    return volume_->source.path.empty() ? std::string("volume in memory") : volume_->source.path;
}

}  // namespace volpaint
