#include "common/volume/reorient.h"

#include <cmath>
#include <optional>

#include "common/volume/orientation.h"

namespace volpaint {

namespace {

std::int64_t extent(const Dims& d, int axis) {
    return axis == 0 ? d.x : axis == 1 ? d.y : d.z;
}

// The matrix of the reordered grid: new column world[c] is old column c, negated when flipped,
// and the origin moves to the old far end of each flipped axis.
Affine reordered_affine(const Affine& m, const AxisCodes& order, const Dims& d) {
    Affine out{};
    for (int row = 0; row < 3; ++row) out[row][3] = m[row][3];
    for (int c = 0; c < 3; ++c) {
        const double sign = order.negative[c] ? -1.0 : 1.0;
        for (int row = 0; row < 3; ++row) {
            out[row][order.world[c]] = sign * m[row][c];
            if (order.negative[c]) out[row][3] += m[row][c] * double(extent(d, c) - 1);
        }
    }
    return out;
}

std::vector<float> reordered_voxels(const Volume& v, const AxisCodes& order, const Dims& to) {
    const Dims& from = v.dims();
    const int channels = v.channels();
    std::vector<float> out(v.data().size());
    std::size_t next = 0;
    std::array<std::int64_t, 3> n{}, o{};
    for (n[2] = 0; n[2] < to.z; ++n[2])
        for (n[1] = 0; n[1] < to.y; ++n[1])
            for (n[0] = 0; n[0] < to.x; ++n[0]) {
                for (int c = 0; c < 3; ++c) {
                    const std::int64_t i = n[order.world[c]];
                    o[c] = order.negative[c] ? extent(from, c) - 1 - i : i;
                }
                const std::size_t at = v.index(o[0], o[1], o[2]);
                for (int ch = 0; ch < channels; ++ch) out[next++] = v.data()[at + ch];
            }
    return out;
}

}  // namespace

bool reorient_to_closest_ras(Volume& volume) {
    const Affine m = voxel_to_world(volume.orientation, volume.spacing());
    const std::optional<AxisCodes> order = closest_world_axes(m);
    if (!order || order->identity()) return false;
    const Dims& d = volume.dims();
    std::array<std::int64_t, 3> dims{};
    for (int c = 0; c < 3; ++c) dims[order->world[c]] = extent(d, c);
    const Dims to{dims[0], dims[1], dims[2]};
    const Affine affine = reordered_affine(m, *order, d);
    Volume out(to, volume.channels(), spacing_of(affine), reordered_voxels(volume, *order, to));
    out.source = volume.source;
    const Orientation& was = volume.orientation;
    out.orientation = orientation_from_affine(affine);
    // Keep what the file said the world is (scanner, aligned, MNI...), now for the new grid.
    if (was.sform_code > 0) out.orientation.sform_code = was.sform_code;
    if (was.qform_code > 0) out.orientation.qform_code = was.qform_code;
    out.orientation.xyzt_units = was.xyzt_units;
    volume = std::move(out);
    return true;
}

}  // namespace volpaint
