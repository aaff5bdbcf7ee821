#include "common/volume/volume_window.h"

#include <algorithm>
#include <stdexcept>

namespace volpaint {

VoxelBox grown_box(const VoxelBox& box, std::int64_t reach, Dims dims) {
    const std::int64_t extent[3] = {dims.x, dims.y, dims.z};
    VoxelBox out;
    for (int a = 0; a < 3; ++a) {
        out.lo[a] = std::clamp<std::int64_t>(box.lo[a] - reach, 0, extent[a]);
        out.hi[a] = std::clamp<std::int64_t>(box.hi[a] + reach, 0, extent[a]);
    }
    return out;
}

VoxelBox plane_box(Dims dims, int axis, std::int64_t index) {
    VoxelBox b{{0, 0, 0}, {dims.x, dims.y, dims.z}};
    b.lo[axis] = index;
    b.hi[axis] = index + 1;
    return b;
}

Volume read_window(const VoxelSource& source, const VoxelBox& box, std::int64_t reach) {
    const SourceLayout& layout = source.layout();
    const Dims grid = layout.dims();
    const VoxelBox w = grown_box(box, reach, grid);
    if (w.empty())
        throw std::invalid_argument(source.name() + ": a window outside the volume's " +
                                    to_string(grid) + " voxels");
    Volume v({w.hi[0] - w.lo[0], w.hi[1] - w.lo[1], w.hi[2] - w.lo[2]}, layout.channels,
             layout.spacing, layout.type, layout.map);
    source.read(0, w, v.stored());
    v.orientation = layout.orientation;
    v.source.path = source.name();
    v.source.datatype = layout.type;
    v.placement = {w.lo, grid};
    return v;
}

}  // namespace volpaint
