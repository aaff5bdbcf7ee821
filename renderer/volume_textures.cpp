#include "renderer/volume_textures.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "common/base/parallel_slabs.h"
#include "common/features/features.h"
#include "renderer/tap_layout.h"

namespace volpaint {

namespace {
std::uint16_t to_unorm16(float v, ValueRange r) {
    const float t = std::clamp((v - r.lo) / r.width(), 0.0f, 1.0f);
    return static_cast<std::uint16_t>(std::lround(t * 65535.0f));
}
}  // namespace

std::vector<std::uint16_t> pack_scalar_taps(const Volume& volume, int texture, ValueRange range) {
    const Dims d = volume.dims();
    std::vector<std::uint16_t> out(std::size_t(d.count()) * 4, 0);
    for (int c = 0; c < kTapsPerTexture; ++c) {
        const int tap = texture * kTapsPerTexture + c;
        if (tap >= kTapCount) break;
        const Offset o = tap_offset(tap);
        std::size_t i = std::size_t(c);
        for (std::int64_t z = 0; z < d.z; ++z)
            for (std::int64_t y = 0; y < d.y; ++y)
                for (std::int64_t x = 0; x < d.x; ++x, i += 4)
                    out[i] =
                        to_unorm16(clamped_value(volume, x + o.dx, y + o.dy, z + o.dz, 0), range);
    }
    return out;
}

std::vector<std::uint16_t> pack_colour(const Volume& volume, ValueRange range) {
    const auto& data = volume.data();
    const std::size_t n = std::size_t(volume.dims().count());
    std::vector<std::uint16_t> out(n * 4, 65535);
    for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) out[i * 4 + c] = to_unorm16(data[i * 3 + c], range);
    return out;
}

namespace {
// Row (y, z) of a volume of dims d, with y and z clamped into it.
const float* row_at(const std::vector<float>& v, const Dims& d, std::int64_t y, std::int64_t z) {
    y = std::clamp<std::int64_t>(y, 0, d.y - 1);
    z = std::clamp<std::int64_t>(z, 0, d.z - 1);
    return v.data() + std::size_t((z * d.y + y) * d.x);
}

// p filtered by [1 2 1] / 4 along x, y and z in turn (borders clamp), into a (b: scratch).
void smooth_121(const Dims& d, const std::vector<float>& p, std::vector<float>& a,
                std::vector<float>& b) {
    a.resize(p.size());
    b.resize(p.size());
    const std::int64_t nx = d.x;
    for_each_slab(d.z, 0, [&](std::int64_t z0, std::int64_t z1) {  // x: within rows
        for (std::int64_t z = z0; z < z1; ++z)
            for (std::int64_t y = 0; y < d.y; ++y) {
                const float* in = row_at(p, d, y, z);
                float* out = a.data() + (in - p.data());
                for (std::int64_t x = 0; x < nx; ++x)
                    out[x] = 0.25f * in[std::max<std::int64_t>(x - 1, 0)] + 0.5f * in[x] +
                             0.25f * in[std::min(x + 1, nx - 1)];
            }
    });
    const auto across_rows = [&](const std::vector<float>& in, std::vector<float>& out, int dy,
                                 int dz) {
        for_each_slab(d.z, 0, [&](std::int64_t z0, std::int64_t z1) {
            for (std::int64_t z = z0; z < z1; ++z)
                for (std::int64_t y = 0; y < d.y; ++y) {
                    const float* lo = row_at(in, d, y - dy, z - dz);
                    const float* mid = row_at(in, d, y, z);
                    const float* hi = row_at(in, d, y + dy, z + dz);
                    float* o = out.data() + (mid - in.data());
                    for (std::int64_t x = 0; x < nx; ++x)
                        o[x] = 0.25f * lo[x] + 0.5f * mid[x] + 0.25f * hi[x];
                }
        });
    };
    across_rows(a, b, 1, 0);
    across_rows(b, a, 0, 1);
}

std::uint16_t unorm16(float t) {  // t in [0, 1]
    return static_cast<std::uint16_t>(t * 65535.0f + 0.5f);
}
}  // namespace

const std::vector<std::uint16_t>& BakedTexels::pack(const Volume& volume,
                                                    const std::vector<float>& p) {
    const Dims d = volume.dims();
    const Spacing s = volume.spacing();
    // 16 bits: on llvmpipe an RGBA16 fetch is cheaper than an RGBA8 one. Every texel is written.
    texels_.resize(std::size_t(d.count()) * 4);
    std::vector<std::uint16_t>& out = texels_;
    // The normal comes from a smoothed probability (central differences of [1 2 1]^3): a baked
    // probability is nearly binary, and its raw gradient shades the voxel staircase.
    smooth_121(d, p, smooth_, scratch_);
    const std::vector<float>& smooth = smooth_;
    const glm::vec3 half_inv_spacing(0.5f / s.x, 0.5f / s.y, 0.5f / s.z);
    // Below a probability change of ~0.1 per voxel the direction is noise: fade it out.
    constexpr float kFullStrength = 0.1f;
    const std::int64_t nx = d.x;
    for_each_slab(d.z, 0, [&](std::int64_t z0, std::int64_t z1) {
        for (std::int64_t z = z0; z < z1; ++z)
            for (std::int64_t y = 0; y < d.y; ++y) {
                const float* row = row_at(smooth, d, y, z);
                const float *ym = row_at(smooth, d, y - 1, z), *yp = row_at(smooth, d, y + 1, z);
                const float *zm = row_at(smooth, d, y, z - 1), *zp = row_at(smooth, d, y, z + 1);
                const std::size_t first = std::size_t(row - smooth.data());
                for (std::int64_t x = 0; x < nx; ++x) {
                    const glm::vec3 per_voxel(
                        row[std::min(x + 1, nx - 1)] - row[std::max<std::int64_t>(x - 1, 0)],
                        yp[x] - ym[x], zp[x] - zm[x]);
                    const glm::vec3 g = per_voxel * half_inv_spacing;
                    const float m = glm::length(g);
                    const float strength =
                        std::min(1.0f, 0.5f * glm::length(per_voxel) / kFullStrength);
                    const glm::vec3 n = m > 0 ? g * (strength / m) : glm::vec3(0.0f);
                    std::uint16_t* texel = &out[(first + std::size_t(x)) * 4];
                    for (int c = 0; c < 3; ++c) texel[c] = unorm16(0.5f + 0.5f * n[c]);
                    texel[3] = unorm16(std::clamp(p[first + std::size_t(x)], 0.0f, 1.0f));
                }
            }
    });
    return out;
}

}  // namespace volpaint
