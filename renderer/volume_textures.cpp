#include "renderer/volume_textures.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "common/base/parallel_slabs.h"
#include "common/base/plane_slabs.h"
#include "common/features/features.h"
#include "renderer/tap_layout.h"

namespace volpaint {

namespace {
std::uint16_t to_unorm16(float v, ValueRange r) {
    const float t = std::clamp((v - r.lo) / r.width(), 0.0f, 1.0f);
    return static_cast<std::uint16_t>(std::lround(t * 65535.0f));
}

// A slab's working buffers stay under this: at 512^3 that is 30 planes of baking at a time.
constexpr std::size_t kSlabBytes = std::size_t(160) << 20;

}  // namespace

std::size_t texel_bytes(TexelFormat format) {
    return format == TexelFormat::Rgba16 ? 8 : 4;
}

std::int64_t planes_per_slab(std::int64_t plane_voxels, std::size_t bytes_per_voxel) {
    return planes_within(kSlabBytes, plane_voxels, bytes_per_voxel);
}

std::optional<ValueRange> exact_byte_range(const Volume& volume) {
    const DataType t = volume.stored_type();
    if (t != DataType::UInt8 && t != DataType::Int8 && t != DataType::RGB24) return std::nullopt;
    const ValueMap& map = volume.value_map();
    if (!map.identity() && !(map.slope > 0)) return std::nullopt;  // lo must map below hi
    if (t == DataType::Int8) return ValueRange{map.value(-128), map.value(127)};
    return ValueRange{map.value(0), map.value(255)};
}

namespace {

// The stored byte as a unorm8 texel over exact_byte_range: itself, int8 offset by 128.
template <typename T>
std::uint8_t texel_byte(T stored) {
    if constexpr (std::is_same_v<T, std::int8_t>)
        return static_cast<std::uint8_t>(int(stored) + 128);
    else
        return static_cast<std::uint8_t>(stored);
}

// Channel c of the taps of texture `texture`, planes [z0, z1), each texel's value from value(x,
// y, z) of the tap's clamped neighbour.
template <typename T, typename Value>
void pack_taps_into(const Dims& d, int texture, std::int64_t z0, std::int64_t z1, T* out,
                    const Value& value) {
    for (int c = 0; c < kTapsPerTexture; ++c) {
        const int tap = texture * kTapsPerTexture + c;
        if (tap >= kTapCount) break;
        const Offset o = tap_offset(tap);
        for_each_slab(z1 - z0, 0, [&](std::int64_t s0, std::int64_t s1) {
            std::size_t i = std::size_t(s0 * d.x * d.y) * 4 + std::size_t(c);
            for (std::int64_t z = z0 + s0; z < z0 + s1; ++z)
                for (std::int64_t y = 0; y < d.y; ++y)
                    for (std::int64_t x = 0; x < d.x; ++x, i += 4)
                        out[i] = value(std::clamp<std::int64_t>(x + o.dx, 0, d.x - 1),
                                       std::clamp<std::int64_t>(y + o.dy, 0, d.y - 1),
                                       std::clamp<std::int64_t>(z + o.dz, 0, d.z - 1));
        });
    }
}

}  // namespace

void pack_scalar_taps(const Volume& volume, int texture, ValueRange range, TexelFormat format,
                      const SlabSink& sink) {
    const Dims d = volume.dims();
    const std::int64_t planes = planes_per_slab(d.x * d.y, texel_bytes(format));
    if (format == TexelFormat::Rgba8) {
        if (!exact_byte_range(volume))
            throw std::logic_error("pack_scalar_taps: RGBA8 taps need 8-bit stored voxels");
        std::vector<std::uint8_t> out;
        volume.visit_stored([&](auto stored) {
            for_each_plane_slab(d.z, planes, [&](std::int64_t z0, std::int64_t z1) {
                out.assign(std::size_t((z1 - z0) * d.x * d.y) * 4, 0);
                pack_taps_into(d, texture, z0, z1, out.data(),
                               [&](std::int64_t x, std::int64_t y, std::int64_t z) {
                                   return texel_byte(stored[volume.index(x, y, z)]);
                               });
                sink(z0, z1, out.data());
            });
        });
        return;
    }
    std::vector<std::uint16_t> out;
    for_each_plane_slab(d.z, planes, [&](std::int64_t z0, std::int64_t z1) {
        out.assign(std::size_t((z1 - z0) * d.x * d.y) * 4, 0);
        pack_taps_into(d, texture, z0, z1, out.data(),
                       [&](std::int64_t x, std::int64_t y, std::int64_t z) {
                           return to_unorm16(volume.at(x, y, z), range);
                       });
        sink(z0, z1, out.data());
    });
}

void pack_colour(const Volume& volume, ValueRange range, TexelFormat format, const SlabSink& sink) {
    const Dims d = volume.dims();
    const std::size_t plane = std::size_t(d.x * d.y);
    const std::int64_t planes = planes_per_slab(d.x * d.y, texel_bytes(format));
    if (format == TexelFormat::Rgba8) {
        if (!exact_byte_range(volume))
            throw std::logic_error("pack_colour: RGBA8 texels need 8-bit stored voxels");
        std::vector<std::uint8_t> out;
        volume.visit_stored([&](auto stored) {
            for_each_plane_slab(d.z, planes, [&](std::int64_t z0, std::int64_t z1) {
                const std::size_t first = std::size_t(z0) * plane, n = std::size_t(z1 - z0) * plane;
                out.assign(n * 4, 255);
                for (std::size_t i = 0; i < n; ++i)
                    for (int c = 0; c < 3; ++c)
                        out[i * 4 + c] = texel_byte(stored[(first + i) * 3 + c]);
                sink(z0, z1, out.data());
            });
        });
        return;
    }
    std::vector<std::uint16_t> out;
    for_each_plane_slab(d.z, planes, [&](std::int64_t z0, std::int64_t z1) {
        const std::size_t first = std::size_t(z0) * plane, n = std::size_t(z1 - z0) * plane;
        out.assign(n * 4, 65535);
        for (std::size_t i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c)
                out[i * 4 + c] = to_unorm16(volume.value((first + i) * 3 + c), range);
        sink(z0, z1, out.data());
    });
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

}  // namespace

namespace {
// Converts t in [0, 1] to the unorm channel type T (uint16 or uint8).
template <class T>
T to_unorm(float t) {
    constexpr float kMax = sizeof(T) == 2 ? 65535.0f : 255.0f;
    return static_cast<T>(static_cast<int>(t * kMax + 0.5f));
}

// The differences of the smoothed probability around voxel x, per voxel along each axis.
struct RowNeighbours {
    const float *row, *ym, *yp, *zm, *zp;
};

// One texel: the normal is the gradient's direction, scaled down to zero where the probability
// is flat (below a change of ~0.1 per voxel the direction is noise); alpha the probability.
template <class T>
inline void write_texel(float dx, float dy, float dz, float p, const glm::vec3& h, T* texel) {
    const float gx = dx * h.x, gy = dy * h.y, gz = dz * h.z;
    const float m2 = gx * gx + gy * gy + gz * gz;
    constexpr float kFullStrength = 0.1f;
    const float strength =
        std::min(1.0f, (0.5f / kFullStrength) * std::sqrt(dx * dx + dy * dy + dz * dz));
    // No branch, so the row loop vectorises: where m2 is 0 so is strength, and k with it; below
    // the floor |g k| < strength still.
    const float k = strength / std::sqrt(std::max(m2, 1e-30f));
    texel[0] = to_unorm<T>(0.5f + 0.5f * gx * k);
    texel[1] = to_unorm<T>(0.5f + 0.5f * gy * k);
    texel[2] = to_unorm<T>(0.5f + 0.5f * gz * k);
    texel[3] = to_unorm<T>(std::clamp(p, 0.0f, 1.0f));
}

// A row of texels. The faces clamp (x - 1 and x + 1 read the row's ends); between them the
// loop has no clamps, so it vectorises.
template <class T>
void pack_row(const RowNeighbours& r, const float* p, std::int64_t nx, const glm::vec3& h, T* out) {
    const auto at = [&](std::int64_t x, std::int64_t xm, std::int64_t xp) {
        write_texel(r.row[xp] - r.row[xm], r.yp[x] - r.ym[x], r.zp[x] - r.zm[x], p[x], h,
                    out + 4 * x);
    };
    at(0, 0, std::min<std::int64_t>(1, nx - 1));
    for (std::int64_t x = 1; x + 1 < nx; ++x)
        write_texel(r.row[x + 1] - r.row[x - 1], r.yp[x] - r.ym[x], r.zp[x] - r.zm[x], p[x], h,
                    out + 4 * x);
    if (nx > 1) at(nx - 1, nx - 2, nx - 1);
}

// The texels of planes [z0, z1) from `smooth` and `p`, both holding planes [a, a + planes).
template <class T>
void pack_baked_planes(const Dims& d, const Spacing& s, std::int64_t a, std::int64_t planes,
                       std::int64_t z0, std::int64_t z1, const std::vector<float>& smooth,
                       const std::vector<float>& p, T* out) {
    const Dims buffer{d.x, d.y, planes};
    const glm::vec3 half_inv_spacing(0.5f / s.x, 0.5f / s.y, 0.5f / s.z);
    for_each_slab(z1 - z0, 0, [&](std::int64_t s0, std::int64_t s1) {
        for (std::int64_t z = z0 + s0 - a; z < z0 + s1 - a; ++z)
            for (std::int64_t y = 0; y < d.y; ++y) {
                const RowNeighbours r{
                    row_at(smooth, buffer, y, z), row_at(smooth, buffer, y - 1, z),
                    row_at(smooth, buffer, y + 1, z), row_at(smooth, buffer, y, z - 1),
                    row_at(smooth, buffer, y, z + 1)};
                const std::size_t at = std::size_t(r.row - smooth.data());
                T* texels = out + (at - std::size_t((z0 - a) * d.x * d.y)) * 4;
                pack_row(r, p.data() + at, d.x, half_inv_spacing, texels);
            }
    });
}
}  // namespace

CellMaxima BakedTexels::pack(const Volume& volume, const ProbabilityPlanes& probability,
                             TexelFormat format, const SlabSink& sink, std::int64_t slab_planes) {
    const Dims d = volume.dims();
    const std::int64_t plane = d.x * d.y;
    CellMaxima maxima(d);
    // Two planes of halo on each side: the normal is a central difference of the smoothed
    // probability, which is itself [1 2 1] along z. Only the volume's own faces clamp.
    constexpr std::int64_t kHalo = 2;
    const std::int64_t planes =
        slab_planes > 0 ? slab_planes : planes_per_slab(plane, 12 + texel_bytes(format));
    for_each_plane_slab(d.z, planes, [&](std::int64_t z0, std::int64_t z1) {
        const std::int64_t a = std::max<std::int64_t>(0, z0 - kHalo);
        const std::int64_t b = std::min(d.z, z1 + kHalo);
        p_.resize(std::size_t((b - a) * plane));
        probability(a, b, p_);
        maxima.add_planes(z0, z1, p_.data() + std::size_t((z0 - a) * plane));
        // The normal comes from a smoothed probability (central differences of [1 2 1]^3): a
        // baked probability is nearly binary, and its raw gradient shades the voxel staircase.
        smooth_121(Dims{d.x, d.y, b - a}, p_, smooth_, scratch_);
        const auto pack_into = [&](auto& texels) {
            texels.resize(std::size_t((z1 - z0) * plane) * 4);
            pack_baked_planes(d, volume.spacing(), a, b - a, z0, z1, smooth_, p_, texels.data());
            sink(z0, z1, texels.data());
        };
        if (format == TexelFormat::Rgba16)
            pack_into(texels16_);
        else
            pack_into(texels8_);
    });
    return maxima;
}

const void* BakedTexels::pack_box(const Dims& box, const Spacing& spacing,
                                  const std::vector<float>& p, TexelFormat format) {
    smooth_121(box, p, smooth_, scratch_);
    const auto pack_into = [&](auto& texels) -> const void* {
        texels.resize(std::size_t(box.count()) * 4);
        pack_baked_planes(box, spacing, 0, box.z, 0, box.z, smooth_, p, texels.data());
        return texels.data();
    };
    if (format == TexelFormat::Rgba16) return pack_into(texels16_);
    return pack_into(texels8_);
}

}  // namespace volpaint
