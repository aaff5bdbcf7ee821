// Where a raw file described by a JSON sidecar keeps its voxels (voxel_file_layout.h).
#include "common/base/byte_order.h"
#include "common/base/byte_stream.h"
#include "common/volume/raw_sidecar.h"
#include "common/volume/voxel_file_layout.h"

namespace volpaint {

std::optional<VoxelFileLayout> raw_voxel_file(const std::string& sidecar_path,
                                              bool allow_outside_data_files) {
    const RawSidecar r = read_raw_sidecar(sidecar_path, allow_outside_data_files);
    if (!is_source_type(r.type)) return std::nullopt;
    if (ByteStream::open_file(r.data_file.string()).compressed()) return std::nullopt;
    return VoxelFileLayout{.name = sidecar_path,
                           .data_file = r.data_file.string(),
                           .offset = r.offset,
                           .dims = r.dims,
                           .type = r.type,
                           .channels = r.channels,
                           .swapped = r.big_endian != host_is_big_endian(),
                           .spacing = r.spacing,
                           .orientation = {},
                           .map = {}};
}

}  // namespace volpaint
