#pragma once
// The grid of bricks every level is cut into: cubes of `edge` voxels from the origin, the last
// ones along an axis cut short by the level's edge. The brick cache, the wire's brick messages and
// the renderer's atlas all name a brick by (level, index) on this grid, so a brick asked for over
// the wire is the brick the cache holds and the atlas uploads.
#include <array>
#include <cstdint>

#include "common/volume/voxel_source.h"

namespace volpaint {

inline constexpr int kBrickEdge = 64;

struct BrickKey {
    int level = 0;
    std::array<std::int64_t, 3> index{};  // brick coordinates along x, y, z
    bool operator==(const BrickKey&) const = default;
};

class BrickGrid {
  public:
    BrickGrid(Dims dims, int edge = kBrickEdge);
    const Dims& dims() const { return dims_; }
    int edge() const { return edge_; }
    // Bricks along x, y and z (at least one per non-empty axis).
    std::array<std::int64_t, 3> counts() const { return counts_; }
    std::int64_t brick_count() const { return counts_[0] * counts_[1] * counts_[2]; }
    // The voxels a brick holds, cut by the level's edge.
    VoxelBox box(const std::array<std::int64_t, 3>& index) const;
    // The brick holding voxel (x, y, z).
    std::array<std::int64_t, 3> brick_of(std::int64_t x, std::int64_t y, std::int64_t z) const;
    // x fastest: the order bricks are numbered in on the wire.
    std::int64_t linear(const std::array<std::int64_t, 3>& index) const;
    std::array<std::int64_t, 3> unlinear(std::int64_t linear) const;

  private:
    Dims dims_;
    int edge_;
    std::array<std::int64_t, 3> counts_{};
};

}  // namespace volpaint
