#include "common/volume/hdf5_volume.h"

#include "common/volume/brick_grid.h"
#include "common/volume/hdf5_source.h"
#include "common/volume/read_values.h"
#include "common/volume/volume_limits.h"
#include "common/volume/voxel_codec.h"

namespace volpaint {

Volume load_hdf5_volume(const std::string& path, const LoadOptions& options) {
    const auto source = open_hdf5_source(path, options.dataset, options);
    const SourceLayout& layout = source->layout();
    checked_float_bytes(layout.dims(), layout.channels, memory_limit_of(options), source->name());
    Volume volume(layout.dims(), layout.channels, layout.spacing);
    volume.orientation = layout.orientation;
    volume.source.path = path;
    volume.source.datatype = layout.type;
    // Slabs of brick-high planes: each a run of the volume's own buffer, in its order.
    const Dims d = layout.dims();
    for (std::int64_t z = 0; z < d.z; z += kBrickEdge) {
        const VoxelBox slab{{0, 0, z}, {d.x, d.y, std::min(z + kBrickEdge, d.z)}};
        read_values(*source, 0, slab,
                    std::span(volume.data())
                        .subspan(volume.index(0, 0, z),
                                 static_cast<std::size_t>(slab.count()) * layout.channels));
    }
    apply_nonfinite_policy(volume, options.nonfinite == NonFinitePolicy::Reject, source->name());
    return volume;
}

}  // namespace volpaint
