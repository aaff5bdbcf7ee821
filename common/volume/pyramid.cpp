#include "common/volume/pyramid.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace volpaint {

namespace {

std::int64_t half_up(std::int64_t d) {
    return (d + 1) / 2;
}

// floor(a / b) for b > 0, also for negative a (C++ division truncates toward zero).
std::int64_t floor_div(std::int64_t a, std::int64_t b) {
    const std::int64_t q = a / b;
    return (a % b != 0 && a < 0) ? q - 1 : q;
}

template <typename T>
T mean_of(double sum, std::int64_t n) {
    if constexpr (std::is_floating_point_v<T>) {
        return static_cast<T>(sum / static_cast<double>(n));
    } else {
        // Round half up: floor((2 * sum + n) / (2 * n)), exact in integers.
        const auto s = static_cast<std::int64_t>(sum);
        return static_cast<T>(floor_div(2 * s + n, 2 * n));
    }
}

// One channel, the common case, fast: at an odd edge the last plane, row or voxel stands in for
// the missing one. That doubles the sum and the count alike, so every mean is of 8 values and
// equals the mean of the voxels present exactly (integers: (2 * 2s + 2n) / (2 * 2n) rounds as
// (2s + n) / 2n; floats: scaling by a power of two is exact).
template <typename T>
void downsample_scalar(std::span<const std::byte> finer_bytes, const VoxelBox& coarse,
                       const VoxelBox& fine, std::span<std::byte> out_bytes) {
    using Sum = std::conditional_t<std::is_floating_point_v<T>, double, std::int64_t>;
    // Values loaded and stored through memcpy, straight from and into the byte buffers: no copy
    // of either box (a 128^3 uint16 box copied per chunk cost a pyramid build a third of its time
    // in page faults).
    const std::byte* f = finer_bytes.data();
    const auto load = [](const std::byte* row, std::int64_t i) {
        T v;
        std::memcpy(&v, row + i * static_cast<std::int64_t>(sizeof(T)), sizeof(T));
        return Sum(v);
    };
    std::byte* out = out_bytes.data();
    const std::int64_t fx = fine.hi[0] - fine.lo[0], fy = fine.hi[1] - fine.lo[1];
    const auto pair = [&](std::int64_t c, int axis) {
        const std::int64_t first = 2 * c - fine.lo[axis];
        return std::pair{first, std::min(2 * c + 1, fine.hi[axis] - 1) - fine.lo[axis]};
    };
    const auto row_at = [&](std::int64_t k, std::int64_t j) {
        return f + (k * fy + j) * fx * static_cast<std::int64_t>(sizeof(T));
    };
    for (std::int64_t z = coarse.lo[2]; z < coarse.hi[2]; ++z) {
        const auto [k0, k1] = pair(z, 2);
        for (std::int64_t y = coarse.lo[1]; y < coarse.hi[1]; ++y) {
            const auto [j0, j1] = pair(y, 1);
            const std::byte *a = row_at(k0, j0), *b = row_at(k0, j1), *c = row_at(k1, j0),
                            *d = row_at(k1, j1);
            for (std::int64_t x = coarse.lo[0]; x < coarse.hi[0]; ++x, out += sizeof(T)) {
                const auto [i0, i1] = pair(x, 0);
                const Sum sum = load(a, i0) + load(a, i1) + load(b, i0) + load(b, i1) +
                                load(c, i0) + load(c, i1) + load(d, i0) + load(d, i1);
                const T mean = mean_of<T>(static_cast<double>(sum), 8);
                std::memcpy(out, &mean, sizeof(T));
            }
        }
    }
}

template <typename T>
void downsample_typed(std::span<const std::byte> finer_bytes, const VoxelBox& coarse,
                      const VoxelBox& fine, int channels, std::span<std::byte> out_bytes) {
    if (channels == 1) return downsample_scalar<T>(finer_bytes, coarse, fine, out_bytes);
    const std::int64_t fx = fine.hi[0] - fine.lo[0], fy = fine.hi[1] - fine.lo[1];
    const std::int64_t nc = channels;
    std::size_t at = 0;
    std::vector<double> sums(static_cast<std::size_t>(nc));
    for (std::int64_t z = coarse.lo[2]; z < coarse.hi[2]; ++z)
        for (std::int64_t y = coarse.lo[1]; y < coarse.hi[1]; ++y)
            for (std::int64_t x = coarse.lo[0]; x < coarse.hi[0]; ++x) {
                std::fill(sums.begin(), sums.end(), 0.0);
                std::int64_t n = 0;
                for (std::int64_t k = 2 * z; k < std::min(2 * z + 2, fine.hi[2]); ++k)
                    for (std::int64_t j = 2 * y; j < std::min(2 * y + 2, fine.hi[1]); ++j)
                        for (std::int64_t i = 2 * x; i < std::min(2 * x + 2, fine.hi[0]); ++i) {
                            const std::int64_t v =
                                ((k - fine.lo[2]) * fy + (j - fine.lo[1])) * fx + (i - fine.lo[0]);
                            for (std::int64_t c = 0; c < nc; ++c) {
                                T value;
                                std::memcpy(&value,
                                            finer_bytes.data() +
                                                static_cast<std::size_t>(v * nc + c) * sizeof(T),
                                            sizeof(T));
                                sums[static_cast<std::size_t>(c)] += static_cast<double>(value);
                            }
                            ++n;
                        }
                for (std::int64_t c = 0; c < nc; ++c, at += sizeof(T)) {
                    const T mean = mean_of<T>(sums[static_cast<std::size_t>(c)], n);
                    std::memcpy(out_bytes.data() + at, &mean, sizeof(T));
                }
            }
}

}  // namespace

std::vector<Dims> pyramid_dims(const Dims& level0, int max_levels) {
    std::vector<Dims> levels{level0};
    const auto top = [](const Dims& d) {
        return d.x <= kPyramidTop && d.y <= kPyramidTop && d.z <= kPyramidTop;
    };
    while ((max_levels > 0 ? static_cast<int>(levels.size()) < max_levels : !top(levels.back()))) {
        const Dims& d = levels.back();
        if (d.x == 1 && d.y == 1 && d.z == 1) break;
        levels.push_back({half_up(d.x), half_up(d.y), half_up(d.z)});
    }
    return levels;
}

VoxelBox finer_box(const VoxelBox& coarse, const Dims& finer) {
    const std::int64_t size[3] = {finer.x, finer.y, finer.z};
    VoxelBox box;
    for (int a = 0; a < 3; ++a) {
        box.lo[a] = 2 * coarse.lo[a];
        box.hi[a] = std::min(2 * coarse.hi[a], size[a]);
    }
    return box;
}

void downsample(std::span<const std::byte> finer, const VoxelBox& coarse, const Dims& finer_dims,
                DataType type, int channels, std::span<std::byte> out) {
    const VoxelBox fine = finer_box(coarse, finer_dims);
    const std::size_t e = type == DataType::RGB24 ? 1 : bytes_per_voxel(type);
    if (finer.size() != static_cast<std::size_t>(fine.count()) * e * channels ||
        out.size() != static_cast<std::size_t>(coarse.count()) * e * channels)
        throw std::invalid_argument("downsample: the buffers do not fit the boxes");
    switch (type) {
        case DataType::UInt8:
        case DataType::RGB24:
            return downsample_typed<std::uint8_t>(finer, coarse, fine, channels, out);
        case DataType::Int8:
            return downsample_typed<std::int8_t>(finer, coarse, fine, channels, out);
        case DataType::UInt16:
            return downsample_typed<std::uint16_t>(finer, coarse, fine, channels, out);
        case DataType::Int16:
            return downsample_typed<std::int16_t>(finer, coarse, fine, channels, out);
        case DataType::UInt32:
            return downsample_typed<std::uint32_t>(finer, coarse, fine, channels, out);
        case DataType::Int32:
            return downsample_typed<std::int32_t>(finer, coarse, fine, channels, out);
        case DataType::Float32:
            return downsample_typed<float>(finer, coarse, fine, channels, out);
        case DataType::Float64:
            return downsample_typed<double>(finer, coarse, fine, channels, out);
    }
}

void downsample_from(const VoxelSource& source, int level, const VoxelBox& coarse,
                     std::span<std::byte> out) {
    const SourceLayout& layout = source.layout();
    const Dims& dims = layout.levels.at(static_cast<std::size_t>(level)).dims;
    const VoxelBox fine = finer_box(coarse, dims);
    std::vector<std::byte> finer(static_cast<std::size_t>(fine.count()) * voxel_bytes(layout));
    source.read(level, fine, finer);
    downsample(finer, coarse, dims, layout.type, layout.channels, out);
}

}  // namespace volpaint
