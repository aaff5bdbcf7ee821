#include "trainer/corrective/slice_regions.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/classify/slice_geometry.h"
#include "trainer/corrective/distance_transform.h"

namespace volpaint {

namespace {
// Calls on_pixel(pixel, linear voxel index) over slice `index` normal to `axis`.
template <class OnPixel>
void for_each_pixel(Dims dims, int axis, std::int64_t index, OnPixel on_pixel) {
    const auto [w, h] = slice_size(dims, axis);
    for (std::int64_t v = 0; v < h; ++v)
        for (std::int64_t u = 0; u < w; ++u) {
            const auto p = slice_voxel(axis, index, u, v);
            on_pixel(std::size_t(v * w + u), (p[2] * dims.y + p[1]) * dims.x + p[0]);
        }
}
}  // namespace

SliceMask mask_of_slice(Dims dims, int axis, std::int64_t index,
                        const std::function<bool(std::int64_t)>& is_on) {
    const auto [w, h] = slice_size(dims, axis);
    SliceMask mask{.width = w, .height = h, .on = std::vector<std::uint8_t>(std::size_t(w * h))};
    for_each_pixel(dims, axis, index,
                   [&](std::size_t pixel, std::int64_t voxel) { mask.on[pixel] = is_on(voxel); });
    return mask;
}

std::vector<float> values_of_slice(std::span<const float> values, Dims dims, int axis,
                                   std::int64_t index) {
    const auto [w, h] = slice_size(dims, axis);
    std::vector<float> out(std::size_t(w * h));
    for_each_pixel(dims, axis, index, [&](std::size_t pixel, std::int64_t voxel) {
        out[pixel] = values[std::size_t(voxel)];
    });
    return out;
}

namespace {

// Labels each on pixel with its region (from 0; -1 off) by flood fill; returns the count.
int label_regions(const SliceMask& mask, std::vector<int>& label) {
    const std::int64_t w = mask.width, h = mask.height;
    label.assign(mask.on.size(), -1);
    std::vector<std::int64_t> stack;
    int regions = 0;
    for (std::int64_t start = 0; start < w * h; ++start) {
        if (!mask.on[std::size_t(start)] || label[std::size_t(start)] >= 0) continue;
        stack.assign(1, start);
        label[std::size_t(start)] = regions;
        while (!stack.empty()) {
            const std::int64_t i = stack.back();
            stack.pop_back();
            const std::int64_t u = i % w, v = i / w;
            const std::int64_t next[4] = {u > 0 ? i - 1 : -1, u + 1 < w ? i + 1 : -1,
                                          v > 0 ? i - w : -1, v + 1 < h ? i + w : -1};
            for (const std::int64_t n : next)
                if (n >= 0 && mask.on[std::size_t(n)] && label[std::size_t(n)] < 0) {
                    label[std::size_t(n)] = regions;
                    stack.push_back(n);
                }
        }
        ++regions;
    }
    return regions;
}

}  // namespace

std::vector<SliceRegion> connected_regions(const SliceMask& mask, std::span<const float> weight) {
    if (mask.on.size() != std::size_t(mask.width * mask.height) ||
        (!weight.empty() && weight.size() != mask.on.size()))
        throw std::invalid_argument("connected_regions: mask or weights do not fit the slice");
    std::vector<int> label;
    const int count = label_regions(mask, label);
    // Off pixels are the seeds: distinct regions are always parted by off pixels (4-connected),
    // so one transform gives every on pixel its distance to its own region's border.
    std::vector<std::uint8_t> off(mask.on.size());
    for (std::size_t i = 0; i < off.size(); ++i) off[i] = !mask.on[i];
    const std::vector<float> depth2 =
        squared_distance_to(off, Dims{mask.width, mask.height, 1}, /*outside_is_seed=*/true);
    std::vector<SliceRegion> regions(static_cast<std::size_t>(count));
    for (std::int64_t i = 0; i < std::int64_t(label.size()); ++i) {
        const int r = label[std::size_t(i)];
        if (r < 0) continue;
        SliceRegion& region = regions[std::size_t(r)];
        ++region.pixels;
        region.weight += weight.empty() ? 1.0 : double(weight[std::size_t(i)]);
        const float d = std::sqrt(depth2[std::size_t(i)]);
        if (d > region.depth)
            region = {region.pixels, region.weight, i % mask.width, i / mask.width, d};
    }
    std::vector<int> order(static_cast<std::size_t>(count));
    for (int r = 0; r < count; ++r) order[std::size_t(r)] = r;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        const SliceRegion &ra = regions[std::size_t(a)], &rb = regions[std::size_t(b)];
        if (ra.weight != rb.weight) return ra.weight > rb.weight;
        return ra.pixels > rb.pixels;  // stable: labels run in first-pixel order
    });
    std::vector<SliceRegion> sorted;
    sorted.reserve(order.size());
    for (const int r : order) sorted.push_back(regions[std::size_t(r)]);
    return sorted;
}

}  // namespace volpaint
