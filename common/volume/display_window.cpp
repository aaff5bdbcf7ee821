#include "common/volume/display_window.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace volpaint {

DisplayWindow DisplayWindow::from_level_width(float level, float width) {
    return {level - 0.5f * width, level + 0.5f * width};
}

namespace {
// Every `stride`-th finite value: a 512^3 volume is 134 M voxels, its percentiles are as good
// from 4 M of them.
std::vector<float> sampled_values(const Volume& volume) {
    constexpr std::size_t kSamples = std::size_t(1) << 22;
    const std::size_t count = volume.value_count();
    const std::size_t stride = std::max<std::size_t>(1, count / kSamples);
    std::vector<float> out;
    out.reserve(count / stride + 1);
    for (std::size_t i = 0; i < count; i += stride) {
        const float v = volume.value(i);
        if (std::isfinite(v)) out.push_back(v);
    }
    return out;
}

float percentile(std::vector<float>& v, double q) {
    const auto k = static_cast<std::size_t>(std::llround(q * double(v.size() - 1)));
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
    return v[k];
}
}  // namespace

DisplayWindow auto_window(const Volume& volume) {
    std::vector<float> v = sampled_values(volume);
    if (v.empty()) return {0, 1};
    const float lo = percentile(v, 0.005), hi = percentile(v, 0.995);
    if (hi > lo) return {lo, hi};
    const auto [min, max] = volume.value_range();  // a nearly constant volume: show it all
    return max > min ? DisplayWindow{min, max} : DisplayWindow{min, min + 1};
}

DisplayWindow initial_window(const Volume& volume) {
    const SourceInfo& source = volume.source;
    if (source.window_width > 0)
        return DisplayWindow::from_level_width(source.window_center, source.window_width);
    return auto_window(volume);
}

DisplayWindow dragged(DisplayWindow w, float dx, float dy, float range, float pixels_per_range) {
    const float per_pixel = (range > 0 ? range : 1.0f) / pixels_per_range;
    const float width = std::max(w.width() + dx * per_pixel, per_pixel);
    return DisplayWindow::from_level_width(w.level() - dy * per_pixel, width);
}

}  // namespace volpaint
