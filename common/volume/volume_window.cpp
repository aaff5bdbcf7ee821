#include "common/volume/volume_window.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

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

Volume read_level(const VoxelSource& source, int level) {
    const SourceLayout& layout = source.layout();
    const SourceLevel& l = layout.levels.at(static_cast<std::size_t>(level));
    const Spacing s{layout.spacing.x * float(l.factor[0]), layout.spacing.y * float(l.factor[1]),
                    layout.spacing.z * float(l.factor[2])};
    Volume v(l.dims, layout.channels, s, layout.type, layout.map);
    source.read(level, {{0, 0, 0}, {l.dims.x, l.dims.y, l.dims.z}}, v.stored());
    v.orientation = layout.orientation;
    v.source.path = source.name();
    v.source.datatype = layout.type;
    return v;
}

Volume sample_level0(const VoxelSource& source, std::array<int, 3> step) {
    const SourceLayout& layout = source.layout();
    const Dims d = layout.dims();
    const auto count = [](std::int64_t n, int k) { return std::max<std::int64_t>(1, n / k); };
    const Dims out{count(d.x, step[0]), count(d.y, step[1]), count(d.z, step[2])};
    const Spacing s{layout.spacing.x * float(step[0]), layout.spacing.y * float(step[1]),
                    layout.spacing.z * float(step[2])};
    Volume v(out, layout.channels, s, layout.type, layout.map);
    const std::size_t bytes = voxel_bytes(layout);
    std::vector<std::byte> plane(std::size_t(d.x * d.y) * bytes);
    const std::span<std::byte> to = v.stored();
    const auto at = [&](std::int64_t i, std::int64_t n, int k) {
        return std::min(n - 1, i * k + k / 2);
    };
    for (std::int64_t z = 0; z < out.z; ++z) {
        source.read(0, plane_box(d, 2, at(z, d.z, step[2])), plane);
        for (std::int64_t y = 0; y < out.y; ++y)
            for (std::int64_t x = 0; x < out.x; ++x) {
                const std::size_t from =
                    std::size_t(at(y, d.y, step[1]) * d.x + at(x, d.x, step[0]));
                const std::size_t into = std::size_t((z * out.y + y) * out.x + x);
                std::copy_n(plane.begin() + std::ptrdiff_t(from * bytes), bytes,
                            to.begin() + std::ptrdiff_t(into * bytes));
            }
    }
    v.orientation = layout.orientation;
    v.source.path = source.name();
    v.source.datatype = layout.type;
    return v;
}

}  // namespace volpaint
