#include "trainer/corrective/distance_transform.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace volpaint {

namespace {

// Far enough that any real distance in a volume is smaller, small enough that sums stay finite.
constexpr float no_seed = 1e20f;

// The 1-D transform of f (squared distances along the other axes) in place, by the lower
// envelope of the parabolas rooted at each sample. v (roots) and z (their bounds) are scratch.
void transform_line(std::vector<float>& f, std::vector<int>& v, std::vector<float>& z) {
    const int n = static_cast<int>(f.size());
    const std::vector<float> g = f;
    v.assign(std::size_t(n), 0);
    z.assign(std::size_t(n) + 1, 0);
    const auto at = [](const auto& a, int i) { return a[std::size_t(i)]; };
    // Where the parabola rooted at q overtakes the one rooted at p.
    const auto meet = [&](int q, int p) {
        return ((at(g, q) + float(q) * float(q)) - (at(g, p) + float(p) * float(p))) /
               (2.0f * float(q - p));
    };
    int k = 0;
    z[0] = -std::numeric_limits<float>::infinity();
    z[1] = std::numeric_limits<float>::infinity();
    for (int q = 1; q < n; ++q) {
        float s = meet(q, at(v, k));
        while (s <= at(z, k)) s = meet(q, at(v, --k));  // z[0] = -inf ends it
        ++k;
        v[std::size_t(k)] = q;
        z[std::size_t(k)] = s;
        z[std::size_t(k) + 1] = std::numeric_limits<float>::infinity();
    }
    k = 0;
    for (int q = 0; q < n; ++q) {
        while (at(z, k + 1) < float(q)) ++k;
        const float d = float(q - at(v, k));
        f[std::size_t(q)] = d * d + at(g, at(v, k));
    }
}

// Runs transform_line along `axis` over every line of the grid. With outside_is_seed, each line
// gets a seed just beyond both ends (then removed), so distances never exceed the edge's.
void transform_axis(std::vector<float>& d, Dims dims, int axis, bool outside_is_seed) {
    const std::int64_t extent[3] = {dims.x, dims.y, dims.z};
    const std::int64_t stride[3] = {1, dims.x, dims.x * dims.y};
    const std::int64_t n = extent[axis], pad = outside_is_seed ? 1 : 0;
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    std::vector<float> line(std::size_t(n + 2 * pad));
    std::vector<int> v;
    std::vector<float> z;
    for (std::int64_t i = 0; i < extent[a]; ++i)
        for (std::int64_t j = 0; j < extent[b]; ++j) {
            const std::int64_t base = i * stride[a] + j * stride[b];
            if (pad) line.front() = line.back() = 0;
            for (std::int64_t t = 0; t < n; ++t)
                line[std::size_t(t + pad)] = d[std::size_t(base + t * stride[axis])];
            transform_line(line, v, z);
            for (std::int64_t t = 0; t < n; ++t)
                d[std::size_t(base + t * stride[axis])] = line[std::size_t(t + pad)];
        }
}

}  // namespace

std::vector<float> squared_distance_to(std::span<const std::uint8_t> seed, Dims dims,
                                       bool outside_is_seed) {
    if (std::int64_t(seed.size()) != dims.count())
        throw std::invalid_argument("distance transform: seed size differs from the grid");
    std::vector<float> d(seed.size());
    for (std::size_t i = 0; i < seed.size(); ++i) d[i] = seed[i] ? 0.0f : no_seed;
    const std::int64_t extent[3] = {dims.x, dims.y, dims.z};
    for (int axis = 0; axis < 3; ++axis)  // a flat axis (a 2-D grid's z) has nothing to add
        if (extent[axis] > 1) transform_axis(d, dims, axis, outside_is_seed);
    return d;
}

}  // namespace volpaint
