#include "renderer/occupancy.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>

#include "common/base/parallel_slabs.h"
#include "common/features/features.h"

namespace volpaint {

namespace {
int ceil_div(std::int64_t a, std::int64_t b) {
    return int((a + b - 1) / b);
}

// Every sample in a brick reads voxels at most 3 away (trilinear footprint plus taps at distance
// 2): a brick's bounds gather the cells it covers and one more cell on every side.
template <class Combine>
std::vector<float> gather_cells(const OccupancyGrid& g, glm::ivec3 cells,
                                const std::vector<float>& v, int channels, float start,
                                Combine combine) {
    const glm::ivec3 k = g.size / kCellSize;
    std::vector<float> out(std::size_t(g.bricks()) * channels, start);
    for (int z = 0; z < g.count.z; ++z)
        for (int y = 0; y < g.count.y; ++y)
            for (int x = 0; x < g.count.x; ++x) {
                const glm::ivec3 b(x, y, z);
                const glm::ivec3 lo = glm::max(b * k - 1, glm::ivec3(0));
                const glm::ivec3 hi = glm::min((b + 1) * k, cells - 1);
                const std::size_t o = std::size_t(g.index(x, y, z)) * channels;
                for (int cz = lo.z; cz <= hi.z; ++cz)
                    for (int cy = lo.y; cy <= hi.y; ++cy)
                        for (int cx = lo.x; cx <= hi.x; ++cx)
                            for (int c = 0; c < channels; ++c) {
                                const std::size_t i =
                                    (std::size_t(cz * cells.y + cy) * cells.x + cx) * channels + c;
                                out[o + c] = combine(out[o + c], v[i]);
                            }
            }
    return out;
}

glm::ivec3 cell_count(const Dims& d) {
    return {ceil_div(d.x, kCellSize), ceil_div(d.y, kCellSize), ceil_div(d.z, kCellSize)};
}

std::size_t cell_of(glm::ivec3 cells, std::int64_t x, std::int64_t y, std::int64_t z) {
    return (std::size_t(z / kCellSize) * cells.y + std::size_t(y / kCellSize)) * cells.x +
           std::size_t(x / kCellSize);
}

// The normalised position of a texel-space coordinate (texel edges at integers, centres at
// i + 0.5), as the shader's uPosScale and uPosOffset map it.
float position_at(float texel_coordinate, std::int64_t n) {
    return normalised_position(texel_coordinate - 0.5f, n);
}

void set_bit(OccupancyMask& mask, int brick) {
    mask[std::size_t(brick) / 32] |= 1u << (brick % 32);
}

float sigmoid_bound(float a) {
    return stable_sigmoid(a);
}
}  // namespace

OccupancyGrid brick_grid_for(const Dims& d) {
    OccupancyGrid g;
    const std::int64_t n[3] = {d.x, d.y, d.z};
    for (int a = 0; a < 3; ++a) {
        const int cells_per_brick = std::max(1, ceil_div(n[a], kMaxBricksPerAxis * kCellSize));
        g.size[a] = cells_per_brick * kCellSize;
        g.count[a] = ceil_div(n[a], g.size[a]);
    }
    return g;
}

// gradient_magnitude along row (y, z) of a scalar volume, a row at a time so that it vectorises;
// stored values through the volume's map, as at() reads them.
void gradient_row(const Volume& v, std::int64_t y, std::int64_t z, std::vector<float>& out) {
    const Dims& d = v.dims();
    const Spacing& s = v.spacing();
    const ValueMap map = v.value_map();
    v.visit_stored([&](auto stored) {
        const auto row = [&](std::int64_t ry, std::int64_t rz) {
            return stored.data() + v.index(0, std::clamp<std::int64_t>(ry, 0, d.y - 1),
                                           std::clamp<std::int64_t>(rz, 0, d.z - 1));
        };
        const auto *mid = row(y, z), *ym = row(y - 1, z), *yp = row(y + 1, z), *zm = row(y, z - 1),
                   *zp = row(y, z + 1);
        const auto value = [&](auto stored_value) { return double(map.value(stored_value)); };
        const double kx = 0.5 / s.x, ky = 0.5 / s.y, kz = 0.5 / s.z;
        const std::int64_t n = d.x;
        for (std::int64_t x = 0; x < n; ++x) {
            const std::int64_t xm = x > 0 ? x - 1 : 0, xp = x + 1 < n ? x + 1 : n - 1;
            const double gx = (value(mid[xp]) - value(mid[xm])) * kx;
            const double gy = (value(yp[x]) - value(ym[x])) * ky;
            const double gz = (value(zp[x]) - value(zm[x])) * kz;
            out[std::size_t(x)] = float(std::sqrt(gx * gx + gy * gy + gz * gz));
        }
    });
}

BrickBounds brick_bounds(const Volume& volume) {
    BrickBounds b;
    b.grid = brick_grid_for(volume.dims());
    b.channels = volume.channels();
    const Dims d = volume.dims();
    const glm::ivec3 cells = cell_count(d);
    const std::size_t n_cells = std::size_t(cells.x) * cells.y * cells.z;
    constexpr float kInf = std::numeric_limits<float>::infinity();
    std::vector<float> lo(n_cells * b.channels, kInf), hi(n_cells * b.channels, -kInf),
        grad(n_cells, 0.0f);
    // Each thread owns whole planes of cells: no two write the same cell.
    for_each_slab(cells.z, 0, [&](std::int64_t cz0, std::int64_t cz1) {
        for (std::int64_t z = cz0 * kCellSize; z < std::min(d.z, cz1 * kCellSize); ++z)
            for (std::int64_t y = 0; y < d.y; ++y)
                for (std::int64_t x = 0; x < d.x; ++x) {
                    const std::size_t i = cell_of(cells, x, y, z);
                    for (int c = 0; c < b.channels; ++c) {
                        const float v = volume.at(x, y, z, c);
                        lo[i * b.channels + c] = std::min(lo[i * b.channels + c], v);
                        hi[i * b.channels + c] = std::max(hi[i * b.channels + c], v);
                    }
                }
    });
    if (b.channels == 1)
        for_each_slab(cells.z, 0, [&](std::int64_t cz0, std::int64_t cz1) {
            std::vector<float> row(std::size_t(d.x));
            for (std::int64_t z = cz0 * kCellSize; z < std::min(d.z, cz1 * kCellSize); ++z)
                for (std::int64_t y = 0; y < d.y; ++y) {
                    gradient_row(volume, y, z, row);
                    for (std::int64_t x = 0; x < d.x; ++x) {
                        float& g = grad[cell_of(cells, x, y, z)];
                        g = std::max(g, row[std::size_t(x)]);
                    }
                }
        });
    const auto min = [](float a, float c) { return std::min(a, c); };
    const auto max = [](float a, float c) { return std::max(a, c); };
    b.lo = gather_cells(b.grid, cells, lo, b.channels, kInf, min);
    b.hi = gather_cells(b.grid, cells, hi, b.channels, -kInf, max);
    b.grad_hi = gather_cells(b.grid, cells, grad, 1, 0.0f, max);
    for (int z = 0; z < b.grid.count.z; ++z)
        for (int y = 0; y < b.grid.count.y; ++y)
            for (int x = 0; x < b.grid.count.x; ++x) {
                const glm::ivec3 br(x, y, z);
                const glm::vec3 first = glm::vec3(br * b.grid.size);
                const glm::vec3 last = glm::vec3((br + 1) * b.grid.size);
                b.pos_lo.push_back({position_at(first.x, d.x), position_at(first.y, d.y),
                                    position_at(first.z, d.z)});
                b.pos_hi.push_back(
                    {position_at(last.x, d.x), position_at(last.y, d.y), position_at(last.z, d.z)});
            }
    return b;
}

BrickBounds coarse_brick_bounds(const Volume& held, int level, const Dims& level0) {
    BrickBounds b;
    b.grid = brick_grid_for(level0);  // level 0's bricks: the march skips as on level 0
    b.channels = held.channels();
    const Dims dc = held.dims();
    const std::int64_t f = std::int64_t(1) << level;
    std::vector<float> grad(std::size_t(dc.count()), 0.0f);
    if (b.channels == 1)
        for_each_slab(dc.z, 0, [&](std::int64_t z0, std::int64_t z1) {
            std::vector<float> row(std::size_t(dc.x));
            for (std::int64_t z = z0; z < z1; ++z)
                for (std::int64_t y = 0; y < dc.y; ++y) {
                    gradient_row(held, y, z, row);
                    std::copy(row.begin(), row.end(),
                              grad.begin() + std::ptrdiff_t((z * dc.y + y) * dc.x));
                }
        });
    const int bricks = b.grid.bricks();
    b.lo.assign(std::size_t(bricks) * b.channels, 0.0f);
    b.hi.assign(std::size_t(bricks) * b.channels, 0.0f);
    b.grad_hi.assign(std::size_t(bricks), 0.0f);
    const Spacing s = held.spacing();
    const float voxel = 2.0f * std::max({s.x, s.y, s.z});
    const std::int64_t n0[3] = {level0.x, level0.y, level0.z}, nc[3] = {dc.x, dc.y, dc.z};
    constexpr std::int64_t kReach = 3;  // level-0 voxels a sample reads around it
    for_each_slab(b.grid.count.z, 0, [&](std::int64_t bz0, std::int64_t bz1) {
        constexpr float kInf = std::numeric_limits<float>::infinity();
        for (int z = int(bz0); z < int(bz1); ++z)
            for (int y = 0; y < b.grid.count.y; ++y)
                for (int x = 0; x < b.grid.count.x; ++x) {
                    const int br[3] = {x, y, z};
                    std::int64_t lo[3], hi[3];  // the coarse voxels under the footprint
                    for (int a = 0; a < 3; ++a) {
                        const std::int64_t first = std::int64_t(br[a]) * b.grid.size[a] - kReach;
                        const std::int64_t last =
                            std::min(n0[a], std::int64_t(br[a] + 1) * b.grid.size[a]) + kReach;
                        lo[a] = std::max<std::int64_t>(0, first < 0 ? 0 : first / f);
                        hi[a] = std::min(nc[a], (last + f - 1) / f);
                    }
                    const std::size_t i = std::size_t(b.grid.index(x, y, z));
                    std::vector<float> vlo(std::size_t(b.channels), kInf),
                        vhi(std::size_t(b.channels), -kInf);
                    float g = 0;
                    for (std::int64_t cz = lo[2]; cz < hi[2]; ++cz)
                        for (std::int64_t cy = lo[1]; cy < hi[1]; ++cy)
                            for (std::int64_t cx = lo[0]; cx < hi[0]; ++cx) {
                                for (int c = 0; c < b.channels; ++c) {
                                    const float v = held.at(cx, cy, cz, c);
                                    vlo[std::size_t(c)] = std::min(vlo[std::size_t(c)], v);
                                    vhi[std::size_t(c)] = std::max(vhi[std::size_t(c)], v);
                                }
                                g = std::max(g, grad[std::size_t((cz * dc.y + cy) * dc.x + cx)]);
                            }
                    for (int c = 0; c < b.channels; ++c) {
                        const float grow = (vhi[std::size_t(c)] - vlo[std::size_t(c)]) + g * voxel;
                        b.lo[i * b.channels + c] = vlo[std::size_t(c)] - grow;
                        b.hi[i * b.channels + c] = vhi[std::size_t(c)] + grow;
                    }
                    b.grad_hi[i] = g * float(f);
                }
    });
    for (int z = 0; z < b.grid.count.z; ++z)
        for (int y = 0; y < b.grid.count.y; ++y)
            for (int x = 0; x < b.grid.count.x; ++x) {
                const glm::vec3 first = glm::vec3(glm::ivec3(x, y, z) * b.grid.size);
                const glm::vec3 last = glm::vec3((glm::ivec3(x, y, z) + 1) * b.grid.size);
                b.pos_lo.push_back({position_at(first.x, n0[0]), position_at(first.y, n0[1]),
                                    position_at(first.z, n0[2])});
                b.pos_hi.push_back({position_at(last.x, n0[0]), position_at(last.y, n0[1]),
                                    position_at(last.z, n0[2])});
            }
    return b;
}

OccupancyMask empty_mask() {
    return OccupancyMask(kOccupancyWords, 0u);
}

float network_upper_bound(const WeightSet& w, const std::vector<float>& lo,
                          const std::vector<float>& hi) {
    float out = w.b2;
    for (int h = 0; h < w.hidden; ++h) {
        float a_lo = w.b1[h], a_hi = w.b1[h];
        for (int i = 0; i < w.inputs; ++i) {
            const float k = w.w1[std::size_t(h) * w.inputs + i];
            a_lo += std::min(k * lo[i], k * hi[i]);
            a_hi += std::max(k * lo[i], k * hi[i]);
        }
        const float k2 = w.w2[h];
        out += k2 >= 0 ? k2 * sigmoid_bound(a_hi) : k2 * sigmoid_bound(a_lo);
    }
    return stable_sigmoid(out);
}

namespace {
// The range input `in` takes over a brick, its positions clamped into `box` (a monotone map, so
// the clamped ends bound the clamped range).
Interval input_range(const BrickBounds& b, const FeatureInput& in, int brick,
                     const PositionBox& box) {
    switch (in.kind) {
        case InputKind::Tap: {
            const std::size_t i = std::size_t(brick) * b.channels + in.channel;
            return {b.lo[i], b.hi[i]};
        }
        case InputKind::GradientMagnitude:
            return {0.0f, b.grad_hi[brick]};
        case InputKind::Position:
        case InputKind::PositionSquared:
        case InputKind::PositionSine:
        case InputKind::PositionCosine:
            break;
    }
    return axis_input_range(in, box.clamp(in.axis, b.pos_lo[brick][in.axis]),
                            box.clamp(in.axis, b.pos_hi[brick][in.axis]));
}
}  // namespace

void mark_live(const BrickBounds& b, const FeatureSpec& spec, const WeightSet& w,
               const MaterialStyle& style, OccupancyMask& mask) {
    const std::vector<FeatureInput> inputs = spec.inputs();
    std::vector<float> lo(inputs.size()), hi(inputs.size());
    for (int brick = 0; brick < b.grid.bricks(); ++brick) {
        for (std::size_t i = 0; i < inputs.size(); ++i) {
            const Interval r = input_range(b, inputs[i], brick, w.box);
            lo[i] = r.lo;
            hi[i] = r.hi;
        }
        if (style.ramp(network_upper_bound(w, lo, hi)) * style.opacity > kInvisibleAlpha)
            set_bit(mask, brick);
    }
}

CellMaxima::CellMaxima(const Dims& dims)
    : dims_(dims),
      cells_(cell_count(dims)),
      max_(std::size_t(cells_.x) * cells_.y * cells_.z, 0.0f) {}

void CellMaxima::add_planes(std::int64_t z0, std::int64_t z1, const float* p) {
    for (std::int64_t z = z0; z < z1; ++z)
        for (std::int64_t y = 0; y < dims_.y; ++y)
            for (std::int64_t x = 0; x < dims_.x; ++x, ++p) {
                float& o = max_[cell_of(cells_, x, y, z)];
                o = std::max(o, *p);
            }
}

void mark_baked(const OccupancyGrid& g, const CellMaxima& maxima, const MaterialStyle& style,
                OccupancyMask& mask) {
    const auto near = gather_cells(g, maxima.cells(), maxima.values(), 1, 0.0f,
                                   [](float a, float c) { return std::max(a, c); });
    for (int brick = 0; brick < g.bricks(); ++brick)
        // Baked probabilities are stored in 8 or 16 bits: below half a step they read as 0.
        if (style.ramp(near[brick]) * style.opacity > kInvisibleAlpha) set_bit(mask, brick);
}

void mark_transfer(const BrickBounds& b, const std::vector<glm::vec4>& table, float range_lo,
                   float range_width, float opacity, OccupancyMask& mask) {
    const int n = int(table.size());
    for (int brick = 0; brick < b.grid.bricks(); ++brick) {
        const auto entry = [&](float v) {
            return std::clamp(int((v - range_lo) / range_width * float(n)), 0, n - 1);
        };
        float alpha = 0;
        // Linear filtering between entries: include one more on each side.
        for (int e = std::max(0, entry(b.lo[brick]) - 1);
             e <= std::min(n - 1, entry(b.hi[brick]) + 1); ++e)
            alpha = std::max(alpha, table[e].a);
        if (alpha * opacity > kInvisibleAlpha) set_bit(mask, brick);
    }
}

}  // namespace volpaint
