#include "common/volume/hdf5_volume.h"

#include "common/volume/brick_grid.h"
#include "common/volume/hdf5_source.h"
#include "common/volume/volume_limits.h"
#include "common/volume/voxel_codec.h"

namespace volpaint {

Volume load_hdf5_volume(const std::string& path, const LoadOptions& options) {
    const auto source = open_hdf5_source(path, options.dataset, options);
    const SourceLayout& layout = source->layout();
    checked_kept_bytes(layout.dims(), layout.channels, layout.type, memory_limit_of(options),
                       source->name());
    // A source's types are all ones a Volume keeps: its bytes go straight into the volume.
    Volume volume(layout.dims(), layout.channels, layout.spacing, layout.type, layout.map);
    volume.orientation = layout.orientation;
    volume.source.path = path;
    volume.source.datatype = layout.type;
    // Slabs of brick-high planes: each a run of the volume's own buffer, in its order.
    const Dims d = layout.dims();
    const std::size_t voxel = voxel_bytes(layout);
    for (std::int64_t z = 0; z < d.z; z += kBrickEdge) {
        const VoxelBox slab{{0, 0, z}, {d.x, d.y, std::min(z + kBrickEdge, d.z)}};
        source->read(0, slab,
                     volume.stored().subspan(volume.index(0, 0, z) / std::size_t(layout.channels) *
                                                 voxel,
                                             static_cast<std::size_t>(slab.count()) * voxel));
    }
    apply_nonfinite_policy(volume, options.nonfinite == NonFinitePolicy::Reject, source->name());
    return volume;
}

}  // namespace volpaint
