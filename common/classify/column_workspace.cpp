#include "common/classify/column_workspace.h"

#include "common/features/features.h"

namespace volpaint::detail {

void ColumnWorkspace::classify(std::int64_t x, std::int64_t z, float* out, Kernel kernel) {
    const Dims& d = volume_.dims();
    for (std::size_t s = 0; s < plan_.sources.size(); ++s) inputs_[s] = gather(s, x, z);
    const Dims g = volume_.grid_dims();
    fold_fixed_inputs(plan_,
                      {normalised_position(volume_.grid_index(0, x), g.x), 0.0f,
                       normalised_position(volume_.grid_index(2, z), g.z)},
                      b1_);
    evaluate_run(plan_, inputs_, b1_, d.y, out, kernel);
}

const float* ColumnWorkspace::gather(std::size_t s, std::int64_t x, std::int64_t z) {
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
                col[y] = clamped_value(volume_, x + src.dx, y + src.dy, z + src.dz, src.channel);
            return col;
    }
}

}  // namespace volpaint::detail
