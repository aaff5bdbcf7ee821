#include "renderer/volume_textures.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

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
// p filtered by [1 2 1] / 4 along one axis (borders clamp).
std::vector<float> smooth_along(const Dims& d, const std::vector<float>& p, int axis) {
    std::vector<float> out(p.size());
    const std::int64_t n[3] = {d.x, d.y, d.z};
    const std::int64_t stride[3] = {1, d.x, d.x * d.y};
    std::size_t i = 0;
    for (std::int64_t z = 0; z < d.z; ++z)
        for (std::int64_t y = 0; y < d.y; ++y)
            for (std::int64_t x = 0; x < d.x; ++x, ++i) {
                const std::int64_t c[3] = {x, y, z};
                const std::int64_t lo = c[axis] > 0 ? stride[axis] : 0;
                const std::int64_t hi = c[axis] + 1 < n[axis] ? stride[axis] : 0;
                out[i] = 0.25f * p[i - lo] + 0.5f * p[i] + 0.25f * p[i + hi];
            }
    return out;
}
}  // namespace

std::vector<std::uint16_t> pack_baked(const Volume& volume, const std::vector<float>& p) {
    const Dims d = volume.dims();
    const Spacing s = volume.spacing();
    // 16 bits: on llvmpipe an RGBA16 fetch is cheaper than an RGBA8 one.
    std::vector<std::uint16_t> out(std::size_t(d.count()) * 4);
    // The normal comes from a smoothed probability (central differences of [1 2 1]^3): a baked
    // probability is nearly binary, and its raw gradient shades the voxel staircase.
    const std::vector<float> smooth = smooth_along(d, smooth_along(d, smooth_along(d, p, 0), 1), 2);
    const auto at = [&](std::int64_t x, std::int64_t y, std::int64_t z) {
        const auto clamp_to = [](std::int64_t i, std::int64_t n) {
            return std::clamp<std::int64_t>(i, 0, n - 1);
        };
        return smooth[std::size_t((clamp_to(z, d.z) * d.y + clamp_to(y, d.y)) * d.x +
                                  clamp_to(x, d.x))];
    };
    // Below a probability change of ~0.1 per voxel the direction is noise: fade it out.
    constexpr float kFullStrength = 0.1f;
    std::size_t i = 0;
    for (std::int64_t z = 0; z < d.z; ++z)
        for (std::int64_t y = 0; y < d.y; ++y)
            for (std::int64_t x = 0; x < d.x; ++x, i += 4) {
                const glm::vec3 per_voxel(at(x + 1, y, z) - at(x - 1, y, z),
                                          at(x, y + 1, z) - at(x, y - 1, z),
                                          at(x, y, z + 1) - at(x, y, z - 1));
                const glm::vec3 g = 0.5f * per_voxel / glm::vec3(s.x, s.y, s.z);
                const float m = std::sqrt(g.x * g.x + g.y * g.y + g.z * g.z);
                const float strength = std::min(
                    1.0f, 0.5f *
                              std::sqrt(per_voxel.x * per_voxel.x + per_voxel.y * per_voxel.y +
                                        per_voxel.z * per_voxel.z) /
                              kFullStrength);
                const glm::vec3 n = m > 0 ? g / m * strength : glm::vec3(0.0f);
                for (int c = 0; c < 3; ++c)
                    out[i + c] =
                        static_cast<std::uint16_t>(std::lround(32767.5f + 32767.5f * n[c]));
                out[i + 3] = static_cast<std::uint16_t>(
                    std::lround(65535.0f * std::clamp(p[i / 4], 0.0f, 1.0f)));
            }
    return out;
}

}  // namespace volpaint
