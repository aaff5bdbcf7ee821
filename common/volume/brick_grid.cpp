#include "common/volume/brick_grid.h"

#include <algorithm>
#include <stdexcept>

namespace volpaint {

namespace {
std::int64_t bricks_along(std::int64_t extent, int edge) {
    return (extent + edge - 1) / edge;
}
}  // namespace

BrickGrid::BrickGrid(Dims dims, int edge) : dims_(dims), edge_(edge) {
    if (edge <= 0) throw std::invalid_argument("brick grid: the brick edge must be positive");
    counts_ = {bricks_along(dims.x, edge), bricks_along(dims.y, edge), bricks_along(dims.z, edge)};
}

VoxelBox BrickGrid::box(const std::array<std::int64_t, 3>& index) const {
    const std::array<std::int64_t, 3> extent{dims_.x, dims_.y, dims_.z};
    VoxelBox b;
    for (int a = 0; a < 3; ++a) {
        b.lo[a] = index[a] * edge_;
        b.hi[a] = std::min(b.lo[a] + edge_, extent[a]);
    }
    return b;
}

std::array<std::int64_t, 3> BrickGrid::brick_of(std::int64_t x, std::int64_t y,
                                                std::int64_t z) const {
    return {x / edge_, y / edge_, z / edge_};
}

std::int64_t BrickGrid::linear(const std::array<std::int64_t, 3>& index) const {
    return (index[2] * counts_[1] + index[1]) * counts_[0] + index[0];
}

std::array<std::int64_t, 3> BrickGrid::unlinear(std::int64_t linear) const {
    const std::int64_t x = linear % counts_[0], rest = linear / counts_[0];
    return {x, rest % counts_[1], rest / counts_[1]};
}

}  // namespace volpaint
