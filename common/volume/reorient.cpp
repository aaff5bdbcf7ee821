#include "common/volume/reorient.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <utility>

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

// The stored voxels in the new axis order, as bytes: any stored type, a voxel's bytes at a time.
std::vector<std::byte> reordered_voxels(const Volume& v, const AxisCodes& order, const Dims& to) {
    const Dims& from = v.dims();
    const std::size_t voxel = v.value_bytes() * std::size_t(v.channels());
    const std::span<const std::byte> in = v.stored();
    std::vector<std::byte> out(in.size());
    std::size_t next = 0;
    std::array<std::int64_t, 3> n{}, o{};
    for (n[2] = 0; n[2] < to.z; ++n[2])
        for (n[1] = 0; n[1] < to.y; ++n[1])
            for (n[0] = 0; n[0] < to.x; ++n[0]) {
                for (int c = 0; c < 3; ++c) {
                    const std::int64_t i = n[order.world[c]];
                    o[c] = order.negative[c] ? extent(from, c) - 1 - i : i;
                }
                const std::size_t at = v.index(o[0], o[1], o[2]) * v.value_bytes();
                std::memcpy(out.data() + next, in.data() + at, voxel);
                next += voxel;
            }
    return out;
}

// Axes that only reverse (LPS to RAS: the usual case) need no second buffer: each voxel swaps
// with its mirror image in place.
void flip_in_place(Volume& v, const AxisCodes& order) {
    const Dims& d = v.dims();
    const std::size_t voxel = v.value_bytes() * std::size_t(v.channels());
    const std::span<std::byte> bytes = v.stored();
    auto mirror = [&](std::int64_t i, int axis) {
        return order.negative[axis] ? extent(d, axis) - 1 - i : i;
    };
    for (std::int64_t z = 0; z < d.z; ++z)
        for (std::int64_t y = 0; y < d.y; ++y)
            for (std::int64_t x = 0; x < d.x; ++x) {
                const std::size_t at = v.index(x, y, z);
                const std::size_t to = v.index(mirror(x, 0), mirror(y, 1), mirror(z, 2));
                if (to <= at) continue;  // each pair once
                std::swap_ranges(bytes.begin() + std::ptrdiff_t(at * v.value_bytes()),
                                 bytes.begin() + std::ptrdiff_t(at * v.value_bytes() + voxel),
                                 bytes.begin() + std::ptrdiff_t(to * v.value_bytes()));
            }
}

}  // namespace

std::optional<RasReordering> closest_ras_reordering(const Orientation& orientation,
                                                    const Spacing& spacing, const Dims& dims) {
    const Affine m = voxel_to_world(orientation, spacing);
    const std::optional<AxisCodes> order = closest_world_axes(m);
    if (!order || order->identity()) return std::nullopt;
    std::array<std::int64_t, 3> to{};
    for (int c = 0; c < 3; ++c) to[order->world[c]] = extent(dims, c);
    const Affine affine = reordered_affine(m, *order, dims);
    RasReordering r{.order = *order,
                    .dims = {to[0], to[1], to[2]},
                    .spacing = spacing_of(affine),
                    .orientation = orientation_from_affine(affine)};
    // Keep what the file said the world is (scanner, aligned, MNI...), now for the new grid.
    if (orientation.sform_code > 0) r.orientation.sform_code = orientation.sform_code;
    if (orientation.qform_code > 0) r.orientation.qform_code = orientation.qform_code;
    r.orientation.xyzt_units = orientation.xyzt_units;
    return r;
}

bool reorient_to_closest_ras(Volume& volume) {
    const std::optional<RasReordering> r =
        closest_ras_reordering(volume.orientation, volume.spacing(), volume.dims());
    if (!r) return false;
    if (r->order.world == std::array<int, 3>{0, 1, 2}) {
        flip_in_place(volume, r->order);
        volume.set_spacing(r->spacing);
    } else {
        Volume out(r->dims, volume.channels(), r->spacing, volume.stored_type(),
                   volume.value_map(), reordered_voxels(volume, r->order, r->dims));
        out.source = volume.source;
        volume = std::move(out);
    }
    volume.orientation = r->orientation;
    return true;
}

}  // namespace volpaint
