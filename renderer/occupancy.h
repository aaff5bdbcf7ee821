#pragma once
// Empty-space skipping: the volume split into at most 32^3 bricks (4 to 8 voxels wide for up to
// 256^3), one bit each saying whether anything could show there. The mask is 1024 uint uniforms,
// so a new weight version still uploads uniforms only. On llvmpipe a branch skips no work, but a
// shorter loop does: the march crosses an empty brick in one iteration.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "common/features/feature_spec.h"
#include "common/learning/weight_set.h"
#include "common/paint/material.h"
#include "common/volume/volume.h"

namespace volpaint {

constexpr int kMaxBricksPerAxis = 32;
constexpr int kCellSize = 4;  // bounds are gathered per 4^3 cell, bricks are whole cells
constexpr int kOccupancyWords = kMaxBricksPerAxis * kMaxBricksPerAxis * kMaxBricksPerAxis / 32;
// A sample whose opacity stays below this is treated as empty (400 of them stay under 0.08).
constexpr float kInvisibleAlpha = 2e-4f;

struct OccupancyGrid {
    glm::ivec3 count{1};  // bricks per axis
    glm::ivec3 size{1};   // voxels per brick (the last one may be partial)
    int bricks() const { return count.x * count.y * count.z; }
    int index(int x, int y, int z) const { return (z * count.y + y) * count.x + x; }
};

OccupancyGrid brick_grid_for(const Dims& dims);

// What every sample inside a brick can read, over the trilinear and neighbour footprint: value
// range per channel, largest gradient magnitude, position range.
struct BrickBounds {
    OccupancyGrid grid;
    int channels = 1;
    std::vector<float> lo, hi;   // [brick * channels + c]
    std::vector<float> grad_hi;  // [brick]
    std::vector<glm::vec3> pos_lo, pos_hi;
};

BrickBounds brick_bounds(const Volume& volume);
// Bounds of level 0's bricks (brick_grid_for(level0), so the march skips as it would on level 0)
// from its level `level` held whole (a streamed source): over the coarse voxels under each
// brick's footprint. A coarse voxel is the mean of the 2^level-cube it covers, so the finer
// voxels spread around it: each brick's value range is grown by its own width on either side and
// by the largest step between neighbouring coarse voxels there, its gradient bound by 2^level (an
// edge the mean spreads over 2^level voxels is that much steeper at level 0). A heuristic, not a
// proof: a feature finer than a coarse voxel that leaves no trace in the means can be skipped.
BrickBounds coarse_brick_bounds(const Volume& held, int level, const Dims& level0);

using OccupancyMask = std::vector<std::uint32_t>;  // kOccupancyWords words, bit = brick index

OccupancyMask empty_mask();
// Interval arithmetic through the network: marks bricks where ramp(probability) * opacity may
// exceed kInvisibleAlpha anywhere. The ramp is monotonic, so the ramp of a bound is a bound: a
// crisp ramp skips every brick whose probability stays below its lower end.
void mark_live(const BrickBounds& bounds, const FeatureSpec& spec, const WeightSet& weights,
               const MaterialStyle& style, OccupancyMask& mask);
// The largest probability in each 4^3 cell: all that mark_baked needs of a baked material,
// gathered slab by slab while it is baked, so no full-size copy of the probabilities is kept.
class CellMaxima {
  public:
    CellMaxima() = default;
    explicit CellMaxima(const Dims& dims);
    // Planes [z0, z1) of probabilities, x fastest.
    void add_planes(std::int64_t z0, std::int64_t z1, const float* probability);
    const glm::ivec3& cells() const { return cells_; }
    const std::vector<float>& values() const { return max_; }

  private:
    Dims dims_{};
    glm::ivec3 cells_{0};
    std::vector<float> max_;
};

void mark_baked(const OccupancyGrid& grid, const CellMaxima& maxima, const MaterialStyle& style,
                OccupancyMask& mask);
void mark_transfer(const BrickBounds& bounds, const std::vector<glm::vec4>& table, float range_lo,
                   float range_width, float opacity, OccupancyMask& mask);

// Upper bound of the network's output for inputs in [lo[i], hi[i]].
float network_upper_bound(const WeightSet& weights, const std::vector<float>& lo,
                          const std::vector<float>& hi);

}  // namespace volpaint
