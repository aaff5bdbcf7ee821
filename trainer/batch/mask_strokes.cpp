#include "trainer/batch/mask_strokes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "common/classify/slice_geometry.h"
#include "trainer/corrective/distance_transform.h"
#include "trainer/corrective/slice_regions.h"

namespace volpaint {

std::pair<std::string, int> parse_mask_source(const std::string& text) {
    const auto colon = text.rfind(':');
    if (colon == std::string::npos || colon + 1 == text.size()) return {text, 0};
    const std::string number = text.substr(colon + 1);
    if (number.find_first_not_of("0123456789") != std::string::npos) return {text, 0};
    const long label = number.size() > 9 ? 0 : std::stol(number);
    if (label < 1)
        throw std::invalid_argument("--paint-from " + text + ": a label is a positive integer");
    return {text.substr(0, colon), int(label)};
}

namespace {
std::array<std::int64_t, 3> region_centre(const LabelVolume& m, const MaskPaintOptions& o,
                                          const std::string& name) {
    const Dims d = m.dims();
    double sum[3] = {0, 0, 0};
    std::int64_t n = 0;
    for (std::int64_t z = 0; z < d.z; ++z)
        for (std::int64_t y = 0; y < d.y; ++y)
            for (std::int64_t x = 0; x < d.x; ++x) {
                const std::uint8_t v = m.at(x, y, z);
                if (o.label ? v != o.label : v == 0) continue;
                sum[0] += double(x), sum[1] += double(y), sum[2] += double(z);
                ++n;
            }
    if (n == 0)
        throw std::invalid_argument(name + ": " +
                                    (o.label ? "no voxel has label " + std::to_string(o.label)
                                             : std::string("the mask is empty")));
    return {std::llround(sum[0] / double(n)), std::llround(sum[1] / double(n)),
            std::llround(sum[2] / double(n))};
}

// Up to `count` centres among `candidates` (pixel indices), at random but spread: each at
// least a disk's diameter from those already taken, where the slice allows.
std::vector<std::int64_t> spread_centres(std::vector<std::int64_t> candidates, std::int64_t width,
                                         int count, double radius, std::mt19937_64& rng) {
    std::shuffle(candidates.begin(), candidates.end(), rng);
    std::vector<std::int64_t> out;
    const double min2 = 4 * radius * radius;
    for (std::int64_t c : candidates) {
        if (int(out.size()) == count) break;
        const bool apart = std::all_of(out.begin(), out.end(), [&](std::int64_t o) {
            const double du = double(c % width - o % width), dv = double(c / width - o / width);
            return du * du + dv * dv >= min2;
        });
        if (apart) out.push_back(c);
    }
    return out;
}

void paint_slice(const LabelVolume& m, const MaskPaintOptions& o, int axis, std::int64_t index,
                 std::mt19937_64& rng, std::vector<Stroke>& material,
                 std::vector<Stroke>& background) {
    const Dims d = m.dims();
    const auto in_region = [&](std::int64_t i) {
        const std::uint8_t v = m.data()[std::size_t(i)];
        return o.label ? v == o.label : v != 0;
    };
    const SliceMask inside = mask_of_slice(d, axis, index, in_region);
    SliceMask outside = inside;
    for (auto& p : outside.on) p = !p;
    const Dims plane{inside.width, inside.height, 1};
    // Squared distance of each pixel to the other class: a disk of radius r fits where it is
    // above r^2 (the slice's edge counts as the other class for disks inside).
    const auto to_outside = squared_distance_to(outside.on, plane, true);
    const auto to_inside = squared_distance_to(inside.on, plane, false);
    const double r2 = o.radius * o.radius, near2 = (o.radius + 10) * (o.radius + 10);
    std::vector<std::int64_t> in, far, near;
    for (std::int64_t i = 0; i < plane.x * plane.y; ++i) {
        if (inside.on[std::size_t(i)] && to_outside[std::size_t(i)] > r2) in.push_back(i);
        if (!inside.on[std::size_t(i)] && to_inside[std::size_t(i)] > r2)
            (to_inside[std::size_t(i)] <= near2 ? near : far).push_back(i);
    }
    const auto stroke = [&](std::int64_t pixel, Paint paint) {
        return Stroke{.axis = axis,
                      .center = slice_voxel(axis, index, pixel % plane.x, pixel / plane.x),
                      .radius = o.radius,
                      .paint = paint};
    };
    for (std::int64_t p : spread_centres(in, plane.x, o.disks_per_slice, o.radius, rng))
        material.push_back(stroke(p, Paint::Material));
    const int half = o.disks_per_slice / 2;
    for (std::int64_t p : spread_centres(near, plane.x, half, o.radius, rng))
        background.push_back(stroke(p, Paint::Background));
    for (std::int64_t p : spread_centres(far, plane.x, o.disks_per_slice - half, o.radius, rng))
        background.push_back(stroke(p, Paint::Background));
}
}  // namespace

std::vector<Stroke> strokes_from_mask(const LabelVolume& mask, const MaskPaintOptions& o,
                                      const std::string& name) {
    const auto centre = region_centre(mask, o, name);
    std::mt19937_64 rng(o.seed);
    std::vector<Stroke> material, background;
    for (int axis = 0; axis < 3; ++axis)
        paint_slice(mask, o, axis, centre[std::size_t(axis)], rng, material, background);
    if (material.empty() || background.empty())
        throw std::invalid_argument(name + ": no room for a disk of radius " +
                                    std::to_string(o.radius) + " " +
                                    (material.empty() ? "inside" : "outside") +
                                    " the region on the slices through its centre");
    material.insert(material.end(), background.begin(), background.end());
    return material;
}

std::vector<Stroke> strokes_from_mask_file(const std::string& source, const Dims& volume_dims,
                                           const LoadOptions& load) {
    const auto [path, label] = parse_mask_source(source);
    // Read as values, not as a 0/1 mask: a label map's region is one value among many.
    const Volume values = load_volume(path, load);
    const Dims d = values.dims();
    if (d != volume_dims)
        throw std::invalid_argument("--paint-from " + path + ": the mask's grid " + to_string(d) +
                                    " differs from the volume's " + to_string(volume_dims));
    LabelVolume region(d, values.spacing());
    for (std::size_t i = 0; i < region.data().size(); ++i) {
        const float v = values.value(i * std::size_t(values.channels()));
        region.data()[i] = label ? std::lround(v) == label : v > 0;
    }
    std::vector<Stroke> strokes = strokes_from_mask(region, {}, source);
    const auto material = std::count_if(strokes.begin(), strokes.end(),
                                        [](const Stroke& s) { return s.paint == Paint::Material; });
    std::printf("%s: %lld material and %lld not-material disks from the region\n", source.c_str(),
                static_cast<long long>(material),
                static_cast<long long>(std::ssize(strokes) - material));
    return strokes;
}

}  // namespace volpaint
