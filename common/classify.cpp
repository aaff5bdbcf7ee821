#include "common/classify.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <vector>

#include "common/classify_kernel.h"
#include "common/features.h"

namespace volpaint {

namespace {

using detail::RowKernelArgs;

constexpr int kPad = 2;  // x neighbours reach two voxels either side

// Where a varying input's values come from, relative to the run (a row along x or a column
// along y).
struct Source {
    enum Kind { Shifted, Gradient, AlongRun } kind;
    int channel = 0, dx = 0, dy = 0, dz = 0;  // Shifted: value at (x + dx, y + dy, z + dz)
    int row = 0;                              // Shifted: the Plan::rows slot of (dy, dz)
    int table = 0;                            // AlongRun: the Plan::run_tables entry
};

// An axis-only input whose axis is constant along a run: folded into the first-layer biases.
struct FixedInput {
    InputKind kind;
    int axis;
    std::vector<float> weights;  // [hidden_padded], pre-scaled like w1t
};

// Everything about a (spec, weights, volume) triple that does not change from run to run.
struct Plan {
    std::vector<Source> sources;
    std::vector<std::pair<int, int>> rows;  // distinct (dy, dz) the sources read
    int reach_y = 0, reach_z = 0;           // the largest |dy| and |dz| among them
    bool gradient = false;
    std::array<int, 4> gradient_rows{};  // the rows slots of +y, -y, +z, -z
    int hidden_padded = 0;
    std::vector<float> w1t, b1, w2;
    float b2 = 0;
    std::vector<FixedInput> fixed;
    std::vector<std::vector<float>> run_tables;  // an axis-only input at each index along the run
};

int row_slot(Plan& p, int dy, int dz) {
    for (std::size_t i = 0; i < p.rows.size(); ++i)
        if (p.rows[i] == std::pair{dy, dz}) return static_cast<int>(i);
    p.rows.emplace_back(dy, dz);
    return static_cast<int>(p.rows.size()) - 1;
}

void check_inputs(const Volume& volume, const FeatureSpec& spec, const WeightSet& weights,
                  std::size_t out_size, std::size_t expected) {
    spec.validate();
    if (volume.channels() != spec.channels)
        throw std::invalid_argument("classify: the volume has " +
                                    std::to_string(volume.channels()) +
                                    " channels, the feature spec " + std::to_string(spec.channels));
    if (!weights.shape_ok() || weights.inputs != spec.input_count())
        throw std::invalid_argument("classify: weights for " + std::to_string(weights.inputs) +
                                    " inputs do not fit a spec with " +
                                    std::to_string(spec.input_count()));
    if (out_size != expected)
        throw std::invalid_argument("classify: output holds " + std::to_string(out_size) +
                                    " values, expected " + std::to_string(expected));
}

// The kernels take weights pre-multiplied by -log2(e) (see classify_kernel.h).
constexpr float kMinusLog2e = -1.44269504088896341f;

// Input `input`'s first-layer weights, one per padded hidden unit, pre-scaled.
std::vector<float> weight_column(const WeightSet& w, int input, int hidden_padded) {
    std::vector<float> column(hidden_padded, 0.0f);
    for (int h = 0; h < w.hidden; ++h)
        column[h] = kMinusLog2e * w.w1[std::size_t(h) * w.inputs + input];
    return column;
}

// The source of one varying input, registering the rows it reads.
Source source_of(Plan& p, const FeatureInput& in, std::int64_t run_length) {
    switch (in.kind) {
        case InputKind::Tap: {
            const Offset o = in.offset;
            return {Source::Shifted, in.channel, o.dx, o.dy, o.dz, row_slot(p, o.dy, o.dz)};
        }
        case InputKind::GradientMagnitude:
            p.gradient = true;
            p.gradient_rows = {row_slot(p, 1, 0), row_slot(p, -1, 0), row_slot(p, 0, 1),
                               row_slot(p, 0, -1)};
            return {Source::Gradient};
        case InputKind::Position:
        case InputKind::PositionSquared:
            break;
    }
    std::vector<float> table(run_length);
    for (std::int64_t i = 0; i < run_length; ++i)
        table[i] = axis_input(in.kind, normalised_position(static_cast<float>(i), run_length));
    p.run_tables.push_back(std::move(table));
    return {.kind = Source::AlongRun, .table = static_cast<int>(p.run_tables.size()) - 1};
}

Plan make_plan(const Volume& volume, const FeatureSpec& spec, const WeightSet& w,
               int run_axis = 0) {  // 0: runs along x (rows), 1: along y (columns)
    Plan p;
    p.hidden_padded = (w.hidden + 3) / 4 * 4;
    const int hp = p.hidden_padded;
    row_slot(p, 0, 0);  // slot 0 is the centre row, the only one read shifted along x
    const Dims& d = volume.dims();
    const std::int64_t run_length = run_axis == 0 ? d.x : d.y;
    const std::vector<FeatureInput> inputs = spec.inputs();
    for (int i = 0; i < static_cast<int>(inputs.size()); ++i) {
        const FeatureInput& in = inputs[i];
        if (in.axis_only() && in.axis != run_axis) {
            p.fixed.push_back({in.kind, in.axis, weight_column(w, i, hp)});
            continue;
        }
        p.sources.push_back(source_of(p, in, run_length));
        const std::vector<float> column = weight_column(w, i, hp);
        p.w1t.insert(p.w1t.end(), column.begin(), column.end());
    }
    for (const auto& [dy, dz] : p.rows) {
        p.reach_y = std::max(p.reach_y, std::abs(dy));
        p.reach_z = std::max(p.reach_z, std::abs(dz));
    }
    p.b1.assign(hp, 0.0f);
    p.w2.assign(hp, 0.0f);
    for (int h = 0; h < w.hidden; ++h) {
        p.b1[h] = kMinusLog2e * w.b1[h];
        p.w2[h] = kMinusLog2e * w.w2[h];
    }
    p.b2 = kMinusLog2e * w.b2;
    return p;
}

// The first-layer biases of a run whose voxel sits at normalised positions `at` along the axes
// constant along it (the run axis's entry is not read).
void fold_fixed_inputs(const Plan& plan, const std::array<float, 3>& at, std::vector<float>& b1) {
    std::copy(plan.b1.begin(), plan.b1.end(), b1.begin());
    for (const FixedInput& f : plan.fixed) {
        const float v = axis_input(f.kind, at[f.axis]);
        for (int h = 0; h < plan.hidden_padded; ++h) b1[h] += f.weights[h] * v;
    }
}

void evaluate(const Plan& plan, std::span<const float* const> inputs, const std::vector<float>& b1,
              std::int64_t count, float* out, Kernel kernel) {
    const RowKernelArgs args{inputs.data(),
                             static_cast<int>(inputs.size()),
                             plan.hidden_padded,
                             plan.w1t.data(),
                             b1.data(),
                             plan.w2.data(),
                             plan.b2,
                             static_cast<int>(count),
                             out};
    if (kernel == Kernel::Avx512)
        detail::evaluate_row_avx512(args);
    else
        detail::evaluate_row_avx2(args);
}

// Per-thread buffers: planar, x-padded copies of the rows a segment reads.
class RowWorkspace {
  public:
    // With plane_cache, the colour rows of one block of y (set_block) are de-interleaved once per
    // plane into a ring of 5 planes (the z reach of 12 neighbours), for callers that walk z in
    // order within a block; otherwise rows are de-interleaved as they are read.
    RowWorkspace(const Plan& plan, const Volume& volume, bool plane_cache)
        : plan_(plan), volume_(volume), channels_(volume.channels()) {
        if (plane_cache && channels_ > 1) planes_.resize(kRing);
        const std::size_t width = volume.dims().x + 2 * kPad;
        rows_.assign(plan.rows.size() * channels_, std::vector<float>(width));
        views_.resize(rows_.size());
        gradient_.resize(volume.dims().x);
        inputs_.resize(plan.sources.size());
        b1_.resize(plan.hidden_padded);
    }

    // The rows [y0, y1) the next classify calls read, widened by the plan's y reach.
    void set_block(std::int64_t y0, std::int64_t y1) {
        block_y0_ = y0;
        block_rows_ = y1 - y0;
        block_lo_ = std::max<std::int64_t>(y0 - plan_.reach_y, 0);
        block_hi_ = std::min<std::int64_t>(y1 + plan_.reach_y, volume_.dims().y);
        std::fill(std::begin(held_), std::end(held_), -1);
    }

    // Classifies voxels [x0, x1) of row (y, z) into out.
    void classify(std::int64_t y, std::int64_t z, std::int64_t x0, std::int64_t x1, float* out,
                  Kernel kernel) {
        const Dims& d = volume_.dims();
        if (!planes_.empty()) prefetch_next_plane(y, z);
        for (std::size_t r = 0; r < plan_.rows.size(); ++r)
            load_row(r, std::clamp<std::int64_t>(y + plan_.rows[r].first, 0, d.y - 1),
                     std::clamp<std::int64_t>(z + plan_.rows[r].second, 0, d.z - 1), x0, x1);
        if (plan_.gradient) compute_gradient(x1 - x0, kernel);
        for (std::size_t s = 0; s < plan_.sources.size(); ++s) inputs_[s] = source(s, x0);
        fold_fixed_inputs(plan_, {0.0f, normalised_position(y, d.y), normalised_position(z, d.z)},
                          b1_);
        evaluate(plan_, inputs_, b1_, x1 - x0, out, kernel);
    }

  private:
    float* row(std::size_t slot, int c) { return rows_[slot * channels_ + c].data() + kPad; }
    // Where a slot's segment is read from: its buffer, or for scalar rows other than the centre
    // (never shifted along x) straight from the volume.
    const float* view(std::size_t slot, int c) const { return views_[slot * channels_ + c]; }

    // Row segment [x0 - kPad, x1 + kPad), clamped at the volume's x borders, planar.
    void load_row(std::size_t slot, std::int64_t y, std::int64_t z, std::int64_t x0,
                  std::int64_t x1) {
        const std::int64_t nx = volume_.dims().x;
        const float* src = volume_.data().data() + volume_.index(0, y, z);
        if (channels_ > 1 && planes_.empty()) {
            deinterleave_row(slot, src, x0, x1);
            return;
        }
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

    // The plane the ring takes in after this one is read from memory while the rows of this one
    // keep the FMA units busy: each row of the block prefetches its share of that plane's block.
    void prefetch_next_plane(std::int64_t y, std::int64_t z) const {
        const std::int64_t next = z + plan_.reach_z + 1;
        if (next >= volume_.dims().z) return;
        const auto* begin = reinterpret_cast<const char*>(volume_.data().data() +
                                                          volume_.index(0, block_lo_, next));
        const std::int64_t bytes = (block_hi_ - block_lo_) * volume_.dims().x * channels_ * 4;
        const std::int64_t share = (bytes + block_rows_ - 1) / block_rows_;
        const std::int64_t from = (y - block_y0_) * share, to = std::min(bytes, from + share);
        for (std::int64_t at = from; at < to; at += 64) __builtin_prefetch(begin + at, 0, 2);
    }

    // Row y of plane z, channel c, de-interleaved: from the ring, whose slot for z holds the
    // block's rows, filled on first use.
    const float* planar_row(std::int64_t y, std::int64_t z, int c) {
        const std::size_t slot = static_cast<std::size_t>(z % kRing);
        const auto nx = static_cast<std::size_t>(volume_.dims().x);
        const std::size_t area = nx * static_cast<std::size_t>(block_hi_ - block_lo_);
        std::vector<float>& p = planes_[slot];
        if (held_[slot] != z) {
            p.resize(3 * area);
            const float* src = volume_.data().data() + volume_.index(0, block_lo_, z);
            float* __restrict r = p.data();
            float* __restrict g = r + area;
            float* __restrict b = g + area;
            for (std::size_t i = 0; i < area; ++i) {
                r[i] = src[3 * i];
                g[i] = src[3 * i + 1];
                b[i] = src[3 * i + 2];
            }
            held_[slot] = z;
        }
        return p.data() + c * area + static_cast<std::size_t>(y - block_lo_) * nx;
    }

    // One loop over all three channels with a constant stride, which the compiler turns into
    // vector loads and permutes; per-channel strided loops run scalar.
    void deinterleave_row(std::size_t slot, const float* src, std::int64_t x0, std::int64_t x1) {
        const std::int64_t nx = volume_.dims().x;
        float* __restrict r = row(slot, 0) - x0;
        float* __restrict g = row(slot, 1) - x0;
        float* __restrict b = row(slot, 2) - x0;
        for (std::int64_t x = x0 - kPad; x < x1 + kPad; ++x) {
            const std::int64_t i = 3 * std::clamp<std::int64_t>(x, 0, nx - 1);
            r[x] = src[i];
            g[x] = src[i + 1];
            b[x] = src[i + 2];
        }
        for (int c = 0; c < 3; ++c) views_[slot * 3 + c] = row(slot, c);
    }

    void compute_gradient(std::int64_t count, Kernel kernel) {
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

    const float* source(std::size_t s, std::int64_t x0) {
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

    const Plan& plan_;
    const Volume& volume_;
    int channels_;
    std::vector<std::vector<float>> rows_;
    std::vector<const float*> views_;
    static constexpr std::size_t kRing = 5;
    std::vector<std::vector<float>> planes_;
    std::int64_t held_[kRing] = {-1, -1, -1, -1, -1};
    std::int64_t block_y0_ = 0, block_rows_ = 1, block_lo_ = 0, block_hi_ = 0;
    std::vector<float> gradient_;
    std::vector<const float*> inputs_;
    std::vector<float> b1_;
};

// Runs along y at a fixed (x, z), for slices normal to x: each source is gathered from its
// strided voxels into a column buffer, then the same kernel evaluates the column.
class ColumnWorkspace {
  public:
    ColumnWorkspace(const Plan& plan, const Volume& volume)
        : plan_(plan), volume_(volume), columns_(plan.sources.size()), inputs_(columns_.size()) {
        for (auto& c : columns_) c.resize(volume.dims().y);
        b1_.resize(plan.hidden_padded);
    }

    void classify(std::int64_t x, std::int64_t z, float* out, Kernel kernel) {
        const Dims& d = volume_.dims();
        for (std::size_t s = 0; s < plan_.sources.size(); ++s) inputs_[s] = gather(s, x, z);
        fold_fixed_inputs(plan_, {normalised_position(x, d.x), 0.0f, normalised_position(z, d.z)},
                          b1_);
        evaluate(plan_, inputs_, b1_, d.y, out, kernel);
    }

  private:
    const float* gather(std::size_t s, std::int64_t x, std::int64_t z) {
        const Source& src = plan_.sources[s];
        float* col = columns_[s].data();
        const std::int64_t ny = volume_.dims().y;
        switch (src.kind) {
            case Source::AlongRun:
                return plan_.run_tables[src.table].data();
            case Source::Gradient:  // in double, as the reference: a column is short
                for (std::int64_t y = 0; y < ny; ++y) col[y] = gradient_magnitude(volume_, x, y, z);
                return col;
            case Source::Shifted:
            default:
                for (std::int64_t y = 0; y < ny; ++y)
                    col[y] =
                        clamped_value(volume_, x + src.dx, y + src.dy, z + src.dz, src.channel);
                return col;
        }
    }

    const Plan& plan_;
    const Volume& volume_;
    std::vector<std::vector<float>> columns_;
    std::vector<const float*> inputs_;
    std::vector<float> b1_;
};

Kernel resolve(Kernel k) {
    const bool has512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                        __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
    if (k == Kernel::Best) return has512 ? Kernel::Avx512 : Kernel::Avx2;
    if (k == Kernel::Avx512 && !has512)
        throw std::invalid_argument("classify: this CPU has no AVX-512");
    return k;
}

int thread_count(const ClassifyOptions& o, std::int64_t work) {
    const int n = o.threads > 0
                      ? o.threads
                      : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    return static_cast<int>(std::clamp<std::int64_t>(work, 1, n));
}

// Rows of y per block, so that the rows one block reads from the 2 * reach_z + 1 planes around z
// (widened by the y reach) stay in a core's L2 cache while the block walks z. 384 KiB measured
// best among 192 KiB..1.5 MiB on 42-8-1 (Zen 5, 1 MiB L2). Where the whole planes fit in
// 768 KiB (scalar 256^2 with 6 neighbours) one block is faster: 24-26 ms against 27-35 ms.
std::int64_t rows_per_block(const Volume& volume, const Plan& plan) {
    constexpr std::int64_t kBudgetBytes = 384 * 1024, kWholePlanesBytes = 768 * 1024;
    const std::int64_t row_bytes = volume.dims().x * volume.channels() * 4;
    const std::int64_t planes = 2 * plan.reach_z + 1;
    if (planes * row_bytes * volume.dims().y <= kWholePlanesBytes) return volume.dims().y;
    const std::int64_t rows = kBudgetBytes / (planes * row_bytes) - 2 * plan.reach_y;
    return std::clamp<std::int64_t>(rows, 8, std::max<std::int64_t>(volume.dims().y, 8));
}

// Classifies every row of the volume into the sink. Each thread takes a contiguous z slab and
// walks it block of y by block, z in order within a block: every row the neighbours read is then
// loaded from memory about once per block instead of once per plane it serves.
template <class Sink>
void for_each_row_parallel(const Volume& volume, const Plan& plan, const ClassifyOptions& o,
                           const Sink& emit) {
    const Dims& d = volume.dims();
    const Kernel kernel = resolve(o.kernel);
    const int threads = thread_count(o, d.z);
    const std::int64_t slab = (d.z + threads - 1) / threads;
    const std::int64_t block = rows_per_block(volume, plan);
    auto worker = [&](int t) {
        RowWorkspace ws(plan, volume, true);
        std::vector<float> probabilities(d.x);
        for (std::int64_t y0 = 0; y0 < d.y; y0 += block) {
            const std::int64_t y1 = std::min(d.y, y0 + block);
            ws.set_block(y0, y1);
            for (std::int64_t z = t * slab; z < std::min(d.z, (t + 1) * slab); ++z)
                for (std::int64_t y = y0; y < y1; ++y) {
                    const auto at = static_cast<std::size_t>((z * d.y + y) * d.x);
                    ws.classify(y, z, 0, d.x, emit.row_buffer(at, probabilities), kernel);
                    emit.finish(at, probabilities);
                }
        }
    };
    std::vector<std::jthread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker, t);
    worker(0);
}

// Where a row's probabilities go: float rows straight into the output, byte rows through a
// per-thread float buffer.
template <class T>
struct RowSink {
    std::span<T> out;
    float* row_buffer(std::size_t at, std::vector<float>& buffer) const {
        if constexpr (std::is_same_v<T, float>)
            return out.data() + at;
        else
            return buffer.data();
    }
    void finish(std::size_t at, const std::vector<float>& buffer) const {
        if constexpr (!std::is_same_v<T, float>) {
            const float* __restrict in = buffer.data();
            std::uint8_t* __restrict bytes = out.data() + at;
            for (std::size_t x = 0; x < buffer.size(); ++x) bytes[x] = probability_to_byte(in[x]);
        }
    }
};

template <class T>
void classify_volume_as(const Volume& volume, const FeatureSpec& spec, const WeightSet& weights,
                        std::span<T> out, const ClassifyOptions& options) {
    check_inputs(volume, spec, weights, out.size(),
                 static_cast<std::size_t>(volume.dims().count()));
    if (out.empty()) return;
    const Plan plan = make_plan(volume, spec, weights);
    for_each_row_parallel(volume, plan, options, RowSink<T>{out});
}

template <class T>
void classify_slice_as(const Volume& volume, const FeatureSpec& spec, const WeightSet& weights,
                       int axis, std::int64_t index, std::span<T> out,
                       const ClassifyOptions& options) {
    const Dims& d = volume.dims();
    const std::int64_t extent[3] = {d.x, d.y, d.z};
    if (axis < 0 || axis > 2) throw std::invalid_argument("classify_slice: axis must be 0, 1 or 2");
    if (index < 0 || index >= extent[axis])
        throw std::invalid_argument("classify_slice: index " + std::to_string(index) +
                                    " outside the volume's " + std::to_string(extent[axis]));
    const std::int64_t u = axis == 0 ? d.y : d.x, v = axis == 2 ? d.y : d.z;
    check_inputs(volume, spec, weights, out.size(), static_cast<std::size_t>(u * v));
    // A slice normal to x has no voxels in common with an x row but one: it runs along y.
    const Plan plan = make_plan(volume, spec, weights, axis == 0 ? 1 : 0);
    const Kernel kernel = resolve(options.kernel);
    RowWorkspace ws(plan, volume, false);
    ColumnWorkspace columns(plan, volume);
    std::vector<float> p(std::max(d.x, d.y));
    auto put = [&](std::size_t at, std::int64_t n) {
        for (std::int64_t i = 0; i < n; ++i) {
            if constexpr (std::is_same_v<T, float>)
                out[at + i] = p[i];
            else
                out[at + i] = probability_to_byte(p[i]);
        }
    };
    for (std::int64_t b = 0; b < v; ++b) {
        if (axis == 0) {
            columns.classify(index, b, p.data(), kernel);
            put(static_cast<std::size_t>(b * u), d.y);
            continue;
        }
        const std::int64_t y = axis == 2 ? b : index, z = axis == 2 ? index : b;
        ws.classify(y, z, 0, d.x, p.data(), kernel);
        put(static_cast<std::size_t>(b * u), d.x);
    }
}

}  // namespace

std::string best_kernel_name() {
    return resolve(Kernel::Best) == Kernel::Avx512 ? "avx512" : "avx2";
}

void classify_volume(const Volume& volume, const FeatureSpec& spec, const WeightSet& weights,
                     std::span<float> out, const ClassifyOptions& options) {
    classify_volume_as(volume, spec, weights, out, options);
}

void classify_volume(const Volume& volume, const FeatureSpec& spec, const WeightSet& weights,
                     std::span<std::uint8_t> out, const ClassifyOptions& options) {
    classify_volume_as(volume, spec, weights, out, options);
}

void classify_slice(const Volume& volume, const FeatureSpec& spec, const WeightSet& weights,
                    int axis, std::int64_t index, std::span<float> out,
                    const ClassifyOptions& options) {
    classify_slice_as(volume, spec, weights, axis, index, out, options);
}

void classify_slice(const Volume& volume, const FeatureSpec& spec, const WeightSet& weights,
                    int axis, std::int64_t index, std::span<std::uint8_t> out,
                    const ClassifyOptions& options) {
    classify_slice_as(volume, spec, weights, axis, index, out, options);
}

void classify_volume_reference(const Volume& volume, const FeatureSpec& spec,
                               const WeightSet& weights, std::span<float> out) {
    check_inputs(volume, spec, weights, out.size(),
                 static_cast<std::size_t>(volume.dims().count()));
    const Dims& d = volume.dims();
    const std::vector<FeatureInput> inputs = spec.inputs();
    std::vector<float> raw(inputs.size());
    std::size_t i = 0;
    for (std::int64_t z = 0; z < d.z; ++z)
        for (std::int64_t y = 0; y < d.y; ++y)
            for (std::int64_t x = 0; x < d.x; ++x, ++i) {
                extract_features(volume, inputs, x, y, z, raw);
                out[i] = weights.evaluate(raw);
            }
}

}  // namespace volpaint
