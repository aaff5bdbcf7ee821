#include "trainer/engine/slice_plane.h"

#include <algorithm>

#include "common/classify/classify.h"
#include "common/classify/slice_geometry.h"
#include "common/features/features.h"
#include "common/volume/volume_window.h"

namespace volpaint {

namespace {
// The slice's two in-plane axes (u fastest), as classify_slice lays them out.
std::array<int, 2> in_plane_axes(int axis) {
    return {axis == 0 ? 1 : 0, axis == 2 ? 1 : 2};
}
}  // namespace

SlicePlane full_plane(const EngineVolume& volume, int axis, std::int64_t index,
                      std::int64_t reach) {
    if (volume.held()) return {axis, index, volume.shared_volume(), index, {1, 1, 1}};
    auto window = std::make_shared<const Volume>(
        read_window(volume.source(), plane_box(volume.dims(), axis, index), reach));
    const std::int64_t local = index - window->placement.origin[std::size_t(axis)];
    return {axis, index, std::move(window), local, {1, 1, 1}};
}

SlicePlane overview_plane(const EngineVolume& volume, int axis, std::int64_t index) {
    if (volume.held()) return full_plane(volume, axis, index, 0);
    const auto f = volume.overview_factor();
    const Dims& od = volume.overview().dims();
    const std::int64_t extent[3] = {od.x, od.y, od.z};
    const std::int64_t local =
        std::clamp<std::int64_t>(index / f[std::size_t(axis)], 0, extent[axis] - 1);
    return {axis, index, volume.shared_overview(), local, f};
}

std::array<std::int64_t, 2> picture_size(const SlicePlane& plane) {
    const auto [w, h] = slice_size(plane.voxels->dims(), plane.axis);
    const std::int64_t k = std::max(1, plane.stride);
    return {(w + k - 1) / k, (h + k - 1) / k};
}

std::array<int, 2> picture_factor(const SlicePlane& plane) {
    const auto [ua, va] = in_plane_axes(plane.axis);
    const int k = std::max(1, plane.stride);
    return {plane.factor[std::size_t(ua)] * k, plane.factor[std::size_t(va)] * k};
}

Dims picture_dims(const SlicePlane& plane) {
    const auto [w, h] = picture_size(plane);
    const auto [ua, va] = in_plane_axes(plane.axis);
    std::int64_t extent[3] = {1, 1, 1};
    extent[ua] = w;
    extent[va] = h;
    return {extent[0], extent[1], extent[2]};
}

int picture_stride(std::int64_t extent, float pixels) {
    if (!(pixels >= 1)) return 1;
    return std::max(1, static_cast<int>(float(extent) / pixels));
}

RgbImage grey_plane(const SlicePlane& plane, std::pair<float, float> range) {
    return grey_slice(*plane.voxels, plane.axis, plane.local_index, range, plane.stride);
}

void classify_picture(const SlicePlane& plane, const FeatureSpec& spec, const WeightSet& weights,
                      std::span<float> out) {
    if (plane.stride <= 1) {
        classify_slice(*plane.voxels, spec, weights, plane.axis, plane.local_index, out,
                       {.threads = 1});
        return;
    }
    const auto [w, h] = picture_size(plane);
    const std::vector<FeatureInput> inputs = spec.inputs();
    std::vector<float> features(inputs.size());
    for (std::int64_t pv = 0; pv < h; ++pv)
        for (std::int64_t pu = 0; pu < w; ++pu) {
            const auto [x, y, z] =
                slice_voxel(plane.axis, plane.local_index, pu * plane.stride, pv * plane.stride);
            extract_features(*plane.voxels, inputs, x, y, z, features, weights.box);
            out[std::size_t(pv * w + pu)] = weights.evaluate(features);
        }
}

}  // namespace volpaint
