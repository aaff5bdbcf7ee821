#include "common/classify/row_workspace.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "common/classify/kernel.h"
#include "common/features/features.h"

namespace volpaint::detail {

void RowWorkspace::set_block(std::int64_t y0, std::int64_t y1) {
    block_y0_ = y0;
    block_rows_ = y1 - y0;
    block_lo_ = std::max<std::int64_t>(y0 - plan_.reach_y, 0);
    block_hi_ = std::min<std::int64_t>(y1 + plan_.reach_y, volume_.dims().y);
    std::fill(std::begin(held_), std::end(held_), -1);
}

void RowWorkspace::classify(std::int64_t y, std::int64_t z, std::int64_t x0, std::int64_t x1,
                            float* out, Kernel kernel) {
    const Dims& d = volume_.dims();
    if (!planes_.empty()) prefetch_next_plane(y, z);
    for (std::size_t r = 0; r < plan_.rows.size(); ++r)
        load_row(r, std::clamp<std::int64_t>(y + plan_.rows[r].first, 0, d.y - 1),
                 std::clamp<std::int64_t>(z + plan_.rows[r].second, 0, d.z - 1), x0, x1);
    if (plan_.gradient) compute_gradient(x1 - x0, kernel);
    for (std::size_t s = 0; s < plan_.sources.size(); ++s) inputs_[s] = source(s, x0);
    const Dims g = volume_.grid_dims();
    fold_fixed_inputs(plan_,
                      {0.0f, normalised_position(volume_.grid_index(1, y), g.y),
                       normalised_position(volume_.grid_index(2, z), g.z)},
                      b1_);
    evaluate_run(plan_, inputs_, b1_, x1 - x0, out, kernel);
}

namespace {

// Values [x0 - kPad, x1 + kPad) of a stored row into dst[x], clamped at the row's ends, through
// the volume's map: the values at() gives, bit for bit.
template <typename T>
void widen_segment(const T* src, const ValueMap& map, std::int64_t nx, std::int64_t x0,
                   std::int64_t x1, float* dst) {
    const std::int64_t lo = std::max<std::int64_t>(x0 - kPad, 0);
    const std::int64_t hi = std::min<std::int64_t>(x1 + kPad, nx);
    for (std::int64_t x = x0 - kPad; x < lo; ++x) dst[x] = map.value(src[0]);
    if (map.identity())
        for (std::int64_t x = lo; x < hi; ++x) dst[x] = static_cast<float>(src[x]);
    else
        for (std::int64_t x = lo; x < hi; ++x) dst[x] = map.value(src[x]);
    for (std::int64_t x = hi; x < x1 + kPad; ++x) dst[x] = map.value(src[nx - 1]);
}

// A stored value as a float: float voxels as they are (their map is the identity), others through
// the map.
template <typename T>
float widened(T v, const ValueMap& map) {
    if constexpr (std::is_same_v<T, float>)
        return v;
    else
        return map.value(v);
}

}  // namespace

void RowWorkspace::load_row(std::size_t slot, std::int64_t y, std::int64_t z, std::int64_t x0,
                            std::int64_t x1) {
    if (channels_ > 1 && planes_.empty()) {
        deinterleave_row(slot, y, z, x0, x1);
        return;
    }
    const std::int64_t nx = volume_.dims().x;
    if (channels_ == 1 && volume_.stored_type() != DataType::Float32) {
        // Stored integers are widened as the row is read; the planes of a float volume are read
        // where they lie.
        volume_.visit_stored([&](auto stored) {
            widen_segment(stored.data() + volume_.index(0, y, z), volume_.value_map(), nx, x0, x1,
                          row(slot, 0) - x0);
        });
        views_[slot] = row(slot, 0);
        return;
    }
    const float* src = channels_ == 1 ? volume_.floats().data() + volume_.index(0, y, z) : nullptr;
    for (int c = 0; c < channels_; ++c) {
        const float* planar = channels_ == 1 ? src : planar_row(y, z, c);
        if (slot != 0) {  // only the centre row is read shifted along x
            views_[slot * channels_ + c] = planar + x0;
            continue;
        }
        float* dst = row(slot, c) - x0;  // dst[x] for x in [x0 - kPad, x1 + kPad)
        const std::int64_t lo = std::max<std::int64_t>(x0 - kPad, 0);
        const std::int64_t hi = std::min<std::int64_t>(x1 + kPad, nx);
        for (std::int64_t x = x0 - kPad; x < lo; ++x) dst[x] = planar[0];
        std::copy(planar + lo, planar + hi, dst + lo);
        for (std::int64_t x = hi; x < x1 + kPad; ++x) dst[x] = planar[nx - 1];
        views_[slot * channels_ + c] = row(slot, c);
    }
}

void RowWorkspace::prefetch_next_plane(std::int64_t y, std::int64_t z) const {
    const std::int64_t next = z + plan_.reach_z + 1;
    if (next >= volume_.dims().z) return;
    const std::int64_t value_bytes = static_cast<std::int64_t>(volume_.value_bytes());
    const auto* begin = reinterpret_cast<const char*>(volume_.stored().data()) +
                        volume_.index(0, block_lo_, next) * value_bytes;
    const std::int64_t bytes = (block_hi_ - block_lo_) * volume_.dims().x * channels_ * value_bytes;
    const std::int64_t share = (bytes + block_rows_ - 1) / block_rows_;
    const std::int64_t from = (y - block_y0_) * share, to = std::min(bytes, from + share);
    for (std::int64_t at = from; at < to; at += 64) __builtin_prefetch(begin + at, 0, 2);
}

const float* RowWorkspace::planar_row(std::int64_t y, std::int64_t z, int c) {
    const std::size_t slot = static_cast<std::size_t>(z % kRing);
    const auto nx = static_cast<std::size_t>(volume_.dims().x);
    const std::size_t area = nx * static_cast<std::size_t>(block_hi_ - block_lo_);
    std::vector<float>& p = planes_[slot];
    if (held_[slot] != z) {
        p.resize(3 * area);
        const ValueMap map = volume_.value_map();
        volume_.visit_stored([&](auto stored) {
            const auto* src = stored.data() + volume_.index(0, block_lo_, z);
            float* __restrict r = p.data();
            float* __restrict g = r + area;
            float* __restrict b = g + area;
            for (std::size_t i = 0; i < area; ++i) {
                r[i] = widened(src[3 * i], map);
                g[i] = widened(src[3 * i + 1], map);
                b[i] = widened(src[3 * i + 2], map);
            }
        });
        held_[slot] = z;
    }
    return p.data() + c * area + static_cast<std::size_t>(y - block_lo_) * nx;
}

void RowWorkspace::deinterleave_row(std::size_t slot, std::int64_t y, std::int64_t z,
                                    std::int64_t x0, std::int64_t x1) {
    const std::int64_t nx = volume_.dims().x;
    float* __restrict r = row(slot, 0) - x0;
    float* __restrict g = row(slot, 1) - x0;
    float* __restrict b = row(slot, 2) - x0;
    const ValueMap map = volume_.value_map();
    volume_.visit_stored([&](auto stored) {
        const auto* src = stored.data() + volume_.index(0, y, z);
        for (std::int64_t x = x0 - kPad; x < x1 + kPad; ++x) {
            const std::int64_t i = 3 * std::clamp<std::int64_t>(x, 0, nx - 1);
            r[x] = widened(src[i], map);
            g[x] = widened(src[i + 1], map);
            b[x] = widened(src[i + 2], map);
        }
    });
    for (int c = 0; c < 3; ++c) views_[slot * 3 + c] = row(slot, c);
}

void RowWorkspace::compute_gradient(std::int64_t count, Kernel kernel) {
    // Float, vectorised; a row whose squares overflow float (values beyond ~1e18) is redone
    // in double, as the reference computes it.
    const Spacing& s = volume_.spacing();
    const auto& r = plan_.gradient_rows;
    const float *c = view(0, 0), *yp = view(r[0], 0), *ym = view(r[1], 0), *zp = view(r[2], 0),
                *zm = view(r[3], 0);
    float* g = gradient_.data();
    const detail::GradientArgs args{
        c, yp, ym, zp, zm, 0.5f / s.x, 0.5f / s.y, 0.5f / s.z, static_cast<int>(count), g};
    const bool fits = kernel == Kernel::Avx512 ? detail::gradient_row_avx512(args)
                                               : detail::gradient_row_avx2(args);
    if (fits) return;
    for (std::int64_t x = 0; x < count; ++x) {
        const double gx = (double(c[x + 1]) - c[x - 1]) / (2.0 * s.x);
        const double gy = (double(yp[x]) - ym[x]) / (2.0 * s.y);
        const double gz = (double(zp[x]) - zm[x]) / (2.0 * s.z);
        g[x] = static_cast<float>(std::sqrt(gx * gx + gy * gy + gz * gz));
    }
}

const float* RowWorkspace::source(std::size_t s, std::int64_t x0) {
    const Source& src = plan_.sources[s];
    switch (src.kind) {
        case Source::Gradient:
            return gradient_.data();
        case Source::AlongRun:
            return plan_.run_tables[src.table].data() + x0;
        case Source::Shifted:
        default:
            break;
    }
    return view(static_cast<std::size_t>(src.row), src.channel) + src.dx;
}

}  // namespace volpaint::detail
