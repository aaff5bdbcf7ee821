#include "trainer/corrective/slice_choice.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace volpaint {

namespace {
// Calls on_voxel(linear, x, y, z) for every voxel, x fastest.
template <class OnVoxel>
void for_each_voxel(Dims dims, OnVoxel on_voxel) {
    std::int64_t i = 0;
    for (std::int64_t z = 0; z < dims.z; ++z)
        for (std::int64_t y = 0; y < dims.y; ++y)
            for (std::int64_t x = 0; x < dims.x; ++x, ++i) on_voxel(i, std::array{x, y, z});
}
}  // namespace

std::array<AxisRange, 3> bounding_box(Dims dims, const std::function<bool(std::int64_t)>& is_in) {
    std::array<AxisRange, 3> box{AxisRange{dims.x, -1}, AxisRange{dims.y, -1},
                                 AxisRange{dims.z, -1}};
    for_each_voxel(dims, [&](std::int64_t i, const std::array<std::int64_t, 3>& p) {
        if (!is_in(i)) return;
        for (int a = 0; a < 3; ++a) {
            box[a].lo = std::min(box[a].lo, p[a]);
            box[a].hi = std::max(box[a].hi, p[a]);
        }
    });
    return box;
}

std::array<std::int64_t, 3> heaviest_slices(Dims dims, std::span<const float> weight,
                                            const std::array<AxisRange, 3>& range) {
    if (std::int64_t(weight.size()) != dims.count())
        throw std::invalid_argument("heaviest_slices: weights do not fit the volume");
    const std::array<std::int64_t, 3> extent{dims.x, dims.y, dims.z};
    std::array<std::vector<double>, 3> sums;
    for (int a = 0; a < 3; ++a) sums[a].assign(std::size_t(extent[a]), 0.0);
    for_each_voxel(dims, [&](std::int64_t i, const std::array<std::int64_t, 3>& p) {
        const double w = weight[std::size_t(i)];
        if (w != 0)
            for (int a = 0; a < 3; ++a) sums[a][std::size_t(p[a])] += w;
    });
    std::array<std::int64_t, 3> best{};
    for (int a = 0; a < 3; ++a) {
        const AxisRange r = range[a].empty() ? AxisRange{0, extent[a] - 1} : range[a];
        best[a] = r.lo;
        for (std::int64_t i = r.lo; i <= r.hi; ++i)
            if (sums[a][std::size_t(i)] > sums[a][std::size_t(best[a])]) best[a] = i;
    }
    return best;
}

}  // namespace volpaint
