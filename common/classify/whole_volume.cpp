#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/base/parallel_slabs.h"
#include "common/classify/classify.h"
#include "common/classify/plan.h"
#include "common/classify/row_workspace.h"

namespace volpaint {

namespace {

using namespace detail;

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
// Planes [first, last) only: row (y, z) goes to the sink at ((z - first) * Y + y) * X.
template <class Sink>
void for_each_row_parallel(const Volume& volume, const Plan& plan, const ClassifyOptions& o,
                           std::int64_t first, std::int64_t last, const Sink& emit) {
    const Dims& d = volume.dims();
    const Kernel kernel = resolve_kernel(o.kernel);
    const std::int64_t block = rows_per_block(volume, plan);
    for_each_slab(last - first, o.threads, [&](std::int64_t s0, std::int64_t s1) {
        const std::int64_t z0 = first + s0, z1 = first + s1;
        RowWorkspace ws(plan, volume, true);
        std::vector<float> probabilities(d.x);
        for (std::int64_t y0 = 0; y0 < d.y; y0 += block) {
            const std::int64_t y1 = std::min(d.y, y0 + block);
            ws.set_block(y0, y1);
            for (std::int64_t z = z0; z < z1; ++z)
                for (std::int64_t y = y0; y < y1; ++y) {
                    const auto at = static_cast<std::size_t>(((z - first) * d.y + y) * d.x);
                    ws.classify(y, z, 0, d.x, emit.row_buffer(at, probabilities), kernel);
                    emit.finish(at, probabilities);
                }
        }
    });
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
    check_classify_inputs(volume, spec, weights, out.size(),
                          static_cast<std::size_t>(volume.dims().count()));
    if (out.empty()) return;
    const Plan plan = make_plan(volume, spec, weights);
    for_each_row_parallel(volume, plan, options, 0, volume.dims().z, RowSink<T>{out});
}

}  // namespace

void classify_planes(const Volume& volume, const FeatureSpec& spec, const WeightSet& weights,
                     std::int64_t first, std::int64_t last, std::span<float> out,
                     const ClassifyOptions& options) {
    const Dims& d = volume.dims();
    if (first < 0 || last > d.z || first > last)
        throw std::invalid_argument("classify planes [" + std::to_string(first) + ", " +
                                    std::to_string(last) + ") outside the volume's " +
                                    std::to_string(d.z) + " planes");
    check_classify_inputs(volume, spec, weights, out.size(),
                          static_cast<std::size_t>((last - first) * d.x * d.y));
    if (out.empty()) return;
    const Plan plan = make_plan(volume, spec, weights);
    for_each_row_parallel(volume, plan, options, first, last, RowSink<float>{out});
}

void classify_volume(const Volume& volume, const FeatureSpec& spec, const WeightSet& weights,
                     std::span<float> out, const ClassifyOptions& options) {
    classify_volume_as(volume, spec, weights, out, options);
}

void classify_volume(const Volume& volume, const FeatureSpec& spec, const WeightSet& weights,
                     std::span<std::uint8_t> out, const ClassifyOptions& options) {
    classify_volume_as(volume, spec, weights, out, options);
}

}  // namespace volpaint
