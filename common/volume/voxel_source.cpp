#include "common/volume/voxel_source.h"

namespace volpaint {

std::size_t element_bytes(DataType type) {
    return type == DataType::RGB24 ? 1 : bytes_per_voxel(type);
}

std::size_t voxel_bytes(const SourceLayout& layout) {
    return element_bytes(layout.type) * static_cast<std::size_t>(layout.channels);
}

}  // namespace volpaint
