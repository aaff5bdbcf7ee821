#include "renderer/brick_texels.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "renderer/tap_layout.h"

namespace volpaint {

namespace {
std::array<std::int64_t, 3> extent_of(const Dims& d) {
    return {d.x, d.y, d.z};
}

// The voxel slot texel i of `brick` shows along axis a (clamped into the level).
std::int64_t voxel_of(const VoxelBox& brick, int a, int i, std::int64_t n) {
    return std::clamp<std::int64_t>(brick.lo[a] + i - kApron, 0, n - 1);
}

std::uint16_t unorm16(float v, ValueRange r) {
    const float t = std::clamp((v - r.lo) / r.width(), 0.0f, 1.0f);
    return static_cast<std::uint16_t>(std::lround(t * 65535.0f));
}
}  // namespace

VoxelBox slot_region(const VoxelBox& brick, const Dims& level) {
    const auto n = extent_of(level);
    VoxelBox r;
    for (int a = 0; a < 3; ++a) {
        r.lo[a] = std::max<std::int64_t>(0, brick.lo[a] - kApron - kSlotReach);
        r.hi[a] = std::min(n[a], brick.lo[a] + kSlotSide - kApron + kSlotReach);
    }
    return r;
}

std::vector<std::uint16_t> slot_taps(const std::vector<float>& values, const VoxelBox& region,
                                     const Dims& level, const VoxelBox& brick, int texture,
                                     ValueRange range) {
    const auto n = extent_of(level);
    const std::int64_t rx = region.hi[0] - region.lo[0], ry = region.hi[1] - region.lo[1];
    const auto value = [&](std::int64_t x, std::int64_t y, std::int64_t z) {
        x = std::clamp<std::int64_t>(x, 0, n[0] - 1) - region.lo[0];
        y = std::clamp<std::int64_t>(y, 0, n[1] - 1) - region.lo[1];
        z = std::clamp<std::int64_t>(z, 0, n[2] - 1) - region.lo[2];
        return values[std::size_t((z * ry + y) * rx + x)];
    };
    std::vector<std::uint16_t> out(std::size_t(kSlotSide) * kSlotSide * kSlotSide * 4, 0);
    for (int c = 0; c < kTapsPerTexture; ++c) {
        const int tap = texture * kTapsPerTexture + c;
        if (tap >= kTapCount) break;
        const Offset o = tap_offset(tap);
        std::size_t i = std::size_t(c);
        for (int k = 0; k < kSlotSide; ++k) {
            const std::int64_t z = voxel_of(brick, 2, k, n[2]) + o.dz;
            for (int j = 0; j < kSlotSide; ++j) {
                const std::int64_t y = voxel_of(brick, 1, j, n[1]) + o.dy;
                for (int x = 0; x < kSlotSide; ++x, i += 4)
                    out[i] = unorm16(value(voxel_of(brick, 0, x, n[0]) + o.dx, y, z), range);
            }
        }
    }
    return out;
}

std::vector<std::uint8_t> cut_slot(const void* texels, const VoxelBox& region, const Dims& level,
                                   const VoxelBox& brick, TexelFormat format) {
    const auto n = extent_of(level);
    const std::size_t bytes = texel_bytes(format);
    const std::int64_t rx = region.hi[0] - region.lo[0], ry = region.hi[1] - region.lo[1];
    const auto* in = static_cast<const std::uint8_t*>(texels);
    std::vector<std::uint8_t> out(std::size_t(kSlotSide) * kSlotSide * kSlotSide * bytes);
    std::uint8_t* at = out.data();
    for (int k = 0; k < kSlotSide; ++k) {
        const std::int64_t z = voxel_of(brick, 2, k, n[2]) - region.lo[2];
        for (int j = 0; j < kSlotSide; ++j) {
            const std::int64_t y = voxel_of(brick, 1, j, n[1]) - region.lo[1];
            for (int i = 0; i < kSlotSide; ++i, at += bytes) {
                const std::int64_t x = voxel_of(brick, 0, i, n[0]) - region.lo[0];
                std::memcpy(at, in + std::size_t((z * ry + y) * rx + x) * bytes, bytes);
            }
        }
    }
    return out;
}

}  // namespace volpaint
