#include "renderer/brick_levels.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "common/volume/pyramid.h"
#include "common/volume/read_values.h"
#include "common/volume/voxel_codec.h"

namespace volpaint {

namespace {

// The stored voxels of `box` at `level`: the source's own level, else the pyramid's 2x2x2 means
// (common/volume/pyramid.h) of the level above, down from the finest level the source has.
std::vector<std::byte> stored_box(const VoxelSource& source, int level, const VoxelBox& box) {
    const SourceLayout& layout = source.layout();
    std::vector<std::byte> out(std::size_t(box.count()) * voxel_bytes(layout));
    if (level < int(layout.levels.size())) {
        source.read(level, box, out);
        return out;
    }
    const Dims finer = level_dims(layout, level - 1);
    const std::vector<std::byte> above = stored_box(source, level - 1, finer_box(box, finer));
    downsample(above, box, finer, layout.type, layout.channels, out);
    return out;
}
}  // namespace

Dims level_dims(const SourceLayout& layout, int level) {
    if (level < int(layout.levels.size())) return layout.levels[std::size_t(level)].dims;
    const Dims d = layout.dims();
    const std::int64_t f = std::int64_t(1) << level;
    return {(d.x + f - 1) / f, (d.y + f - 1) / f, (d.z + f - 1) / f};
}

std::vector<float> read_values(const VoxelSource& source, int level, const VoxelBox& box) {
    if (level < 0) throw std::invalid_argument(source.name() + ": negative level");
    const SourceLayout& layout = source.layout();
    std::vector<float> out(std::size_t(box.count()) * std::size_t(layout.channels));
    if (level < int(layout.levels.size())) {
        volpaint::read_values(source, level, box, out);
        return out;
    }
    const std::vector<std::byte> stored = stored_box(source, level, box);
    decode_voxels({reinterpret_cast<const std::uint8_t*>(stored.data()), stored.size()},
                  layout.type, false, layout.map.slope, layout.map.inter, out);
    return out;
}

Volume read_level_volume(const VoxelSource& source, int level) {
    const Dims d = level_dims(source.layout(), level);
    const float f = float(std::int64_t(1) << level);
    const Spacing s0 = source.layout().spacing;
    VoxelBox all;
    all.hi = {d.x, d.y, d.z};
    Volume v(d, source.layout().channels, Spacing{s0.x * f, s0.y * f, s0.z * f},
             read_values(source, level, all));
    v.orientation = source.layout().orientation;
    return v;
}

}  // namespace volpaint
