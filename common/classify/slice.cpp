#include <algorithm>
#include <vector>

#include "common/classify/classify.h"
#include "common/classify/column_workspace.h"
#include "common/classify/plan.h"
#include "common/classify/row_workspace.h"

namespace volpaint {

namespace {

using namespace detail;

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
    check_classify_inputs(volume, spec, weights, out.size(), static_cast<std::size_t>(u * v));
    // A slice normal to x has no voxels in common with an x row but one: it runs along y.
    const Plan plan = make_plan(volume, spec, weights, axis == 0 ? 1 : 0);
    const Kernel kernel = resolve_kernel(options.kernel);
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

}  // namespace volpaint
