#include "common/volume/read_values.h"

#include <stdexcept>
#include <vector>

#include "common/volume/voxel_codec.h"

namespace volpaint {

void read_values(const VoxelSource& source, int level, const VoxelBox& box, std::span<float> out) {
    const SourceLayout& layout = source.layout();
    if (out.size() !=
        static_cast<std::size_t>(box.count()) * static_cast<std::size_t>(layout.channels))
        throw std::invalid_argument("read_values: " + std::to_string(out.size()) +
                                    " floats for a box of " + std::to_string(box.count()) +
                                    " voxels of " + std::to_string(layout.channels) +
                                    " channel(s)");
    std::vector<std::byte> stored(static_cast<std::size_t>(box.count()) * voxel_bytes(layout));
    source.read(level, box, stored);
    decode_voxels({reinterpret_cast<const std::uint8_t*>(stored.data()), stored.size()},
                  layout.type, false, layout.map.slope, layout.map.inter, out);
}

}  // namespace volpaint
