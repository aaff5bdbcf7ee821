#include "renderer/brick_levels.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "common/volume/read_values.h"

namespace volpaint {

namespace {

std::vector<float> stored_values(const VoxelSource& source, int level, const VoxelBox& box) {
    std::vector<float> out(std::size_t(box.count()) * std::size_t(source.layout().channels));
    volpaint::read_values(source, level, box, out);
    return out;
}

// The mean of each 2^k-cube of level 0 under `box` at level k (cut by the volume's faces).
std::vector<float> mean_values(const VoxelSource& source, int level, const VoxelBox& box) {
    const Dims d0 = source.layout().dims();
    const std::int64_t f = std::int64_t(1) << level;
    const std::array<std::int64_t, 3> n0{d0.x, d0.y, d0.z};
    VoxelBox fine;
    for (int a = 0; a < 3; ++a) {
        fine.lo[a] = box.lo[a] * f;
        fine.hi[a] = std::min(box.hi[a] * f, n0[a]);
    }
    const std::vector<float> v = stored_values(source, 0, fine);
    const int c = source.layout().channels;
    const std::int64_t fx = fine.hi[0] - fine.lo[0], fy = fine.hi[1] - fine.lo[1];
    const std::int64_t bx = box.hi[0] - box.lo[0], by = box.hi[1] - box.lo[1];
    std::vector<double> sum(std::size_t(box.count()) * c, 0.0);
    std::vector<int> count(std::size_t(box.count()), 0);
    for (std::int64_t z = 0; z < fine.hi[2] - fine.lo[2]; ++z)
        for (std::int64_t y = 0; y < fy; ++y)
            for (std::int64_t x = 0; x < fx; ++x) {
                const std::size_t o = std::size_t(((z / f) * by + y / f) * bx + x / f);
                ++count[o];
                for (int k = 0; k < c; ++k)
                    sum[o * c + k] += v[std::size_t(((z * fy + y) * fx + x) * c + k)];
            }
    std::vector<float> out(sum.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = float(sum[i] / count[i / c]);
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
    if (level < int(source.layout().levels.size())) return stored_values(source, level, box);
    return mean_values(source, level, box);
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
