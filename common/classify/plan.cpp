#include "common/classify/plan.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "common/features/features.h"

namespace volpaint::detail {

void check_classify_inputs(const Volume& volume, const FeatureSpec& spec, const WeightSet& weights,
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

namespace {

int row_slot(Plan& p, int dy, int dz) {
    for (std::size_t i = 0; i < p.rows.size(); ++i)
        if (p.rows[i] == std::pair{dy, dz}) return static_cast<int>(i);
    p.rows.emplace_back(dy, dz);
    return static_cast<int>(p.rows.size()) - 1;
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

// The source of one input that is not axis-only, registering the rows it reads.
Source source_of(Plan& p, const FeatureInput& in) {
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
        case InputKind::PositionSine:
        case InputKind::PositionCosine:
            break;
    }
    throw std::logic_error("classify plan: an axis-only input has no source of its own");
}

// An axis-only input at index i of the n voxels along its axis, clamped into the weights' box.
float axis_input_at(const Plan& p, const FeatureInput& in, std::int64_t i, std::int64_t n) {
    return axis_input(in, p.box.clamp(in.axis, normalised_position(static_cast<float>(i), n)));
}

// The fixed inputs' share of the first-layer biases at every index of the axes they lie on.
void tabulate_fixed_inputs(Plan& p, const Dims& grid) {
    const std::int64_t extent[3] = {grid.x, grid.y, grid.z};
    const auto hp = static_cast<std::size_t>(p.hidden_padded);
    for (const FixedInput& f : p.fixed) {
        AxisBias& bias = p.axis_bias[f.input.axis];
        const std::int64_t n = extent[f.input.axis];
        if (bias.extent == 0) bias = {n, std::vector<float>(static_cast<std::size_t>(n) * hp)};
        for (std::int64_t i = 0; i < n; ++i) {
            const float v = axis_input_at(p, f.input, i, n);
            float* row = bias.table.data() + static_cast<std::size_t>(i) * hp;
            for (std::size_t h = 0; h < hp; ++h) row[h] += f.weights[h] * v;
        }
    }
}

// The axis-only inputs along the run. One is a varying input like any other, with a table of
// its values along the run; two or more are weighted and summed per hidden unit at each index
// along it (in double, rounded once): one AlongRun source per padded hidden unit, after the
// others, costs an add per unit where they cost a multiply-add each. (For a single input the
// per-unit tables, hidden_padded of them in the cache, measured slower than its one FMA.)
void tabulate_run_inputs(Plan& p, const std::vector<FixedInput>& along, std::int64_t n,
                         std::int64_t origin, std::int64_t grid) {
    if (along.size() == 1) {
        std::vector<float>& table = p.run_tables.emplace_back(static_cast<std::size_t>(n));
        for (std::int64_t i = 0; i < n; ++i)
            table[i] = axis_input_at(p, along[0].input, origin + i, grid);
        p.sources.push_back({.kind = Source::AlongRun, .table = 0});
        p.w1t.insert(p.w1t.end(), along[0].weights.begin(), along[0].weights.end());
        return;
    }
    if (along.empty()) return;
    const int hp = p.hidden_padded;
    std::vector<std::vector<double>> sums(hp, std::vector<double>(static_cast<std::size_t>(n)));
    for (const FixedInput& f : along)
        for (std::int64_t i = 0; i < n; ++i) {
            const double v = axis_input_at(p, f.input, origin + i, grid);
            for (int h = 0; h < hp; ++h) sums[h][i] += double(f.weights[h]) * v;
        }
    for (int h = 0; h < hp; ++h) {
        std::vector<float>& table = p.run_tables.emplace_back(sums[h].size());
        std::transform(sums[h].begin(), sums[h].end(), table.begin(),
                       [](double v) { return static_cast<float>(v); });
        p.sources.push_back({.kind = Source::AlongRun, .table = h});
    }
    p.unit_tables = hp;
}

// The index i whose normalised_position(i, n) is exactly p, or -1 for any other position.
std::int64_t index_of_position(float p, std::int64_t n) {
    const std::int64_t i = n > 1 ? std::lround(double(p) * double(n - 1)) : 0;
    if (i < 0 || i >= n || normalised_position(static_cast<float>(i), n) != p) return -1;
    return i;
}

}  // namespace

Plan make_plan(const Volume& volume, const FeatureSpec& spec, const WeightSet& w, int run_axis) {
    Plan p;
    p.box = w.box;
    p.hidden_padded = (w.hidden + 3) / 4 * 4;
    const int hp = p.hidden_padded;
    row_slot(p, 0, 0);  // slot 0 is the centre row, the only one read shifted along x
    const Dims& d = volume.dims();
    const std::int64_t run_length = run_axis == 0 ? d.x : d.y;
    const std::vector<FeatureInput> inputs = spec.inputs();
    std::vector<FixedInput> along_run;
    for (int i = 0; i < static_cast<int>(inputs.size()); ++i) {
        const FeatureInput& in = inputs[i];
        if (in.axis_only()) {
            (in.axis == run_axis ? along_run : p.fixed).push_back({in, weight_column(w, i, hp)});
            continue;
        }
        p.sources.push_back(source_of(p, in));
        const std::vector<float> column = weight_column(w, i, hp);
        p.w1t.insert(p.w1t.end(), column.begin(), column.end());
    }
    // Positions are the grid's: a window of a larger volume classifies as the whole would.
    const Dims g = volume.grid_dims();
    tabulate_fixed_inputs(p, g);
    tabulate_run_inputs(p, along_run, run_length, volume.placement.origin[run_axis],
                        run_axis == 0 ? g.x : g.y);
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

void fold_fixed_inputs(const Plan& plan, const std::array<float, 3>& at, std::vector<float>& b1) {
    std::copy(plan.b1.begin(), plan.b1.end(), b1.begin());
    const auto hp = static_cast<std::size_t>(plan.hidden_padded);
    for (int a = 0; a < 3; ++a) {
        const AxisBias& bias = plan.axis_bias[a];
        if (bias.extent == 0) continue;
        const std::int64_t i = index_of_position(at[a], bias.extent);
        if (i >= 0) {
            const float* row = bias.table.data() + static_cast<std::size_t>(i) * hp;
            for (std::size_t h = 0; h < hp; ++h) b1[h] += row[h];
            continue;
        }
        for (const FixedInput& f : plan.fixed) {
            if (f.input.axis != a) continue;
            const float v = axis_input(f.input, plan.box.clamp(a, at[a]));
            for (std::size_t h = 0; h < hp; ++h) b1[h] += f.weights[h] * v;
        }
    }
}

}  // namespace volpaint::detail
