#pragma once
// The CPU classifier's plan: what a (spec, weights, volume) triple makes of FeatureSpec::inputs()
// for runs of voxels along x (rows) or y (columns): the varying inputs and where each comes from,
// the rows they read, and the axis-only inputs, which cost no multiply-add per voxel: those whose
// axis is constant along a run are folded into the first-layer biases, and those along the run
// into one table per hidden unit that the kernel adds to its accumulator. Shared by the row and
// column workspaces; internal to classification.
#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "common/classify/classify.h"
#include "common/features/feature_spec.h"
#include "common/learning/weight_set.h"
#include "common/volume/volume.h"

namespace volpaint::detail {

// Where a varying input's values come from, relative to the run (a row along x or a column
// along y).
// The AlongRun sources come last: one axis-only input along the run, or one per padded hidden
// unit (see Plan::unit_tables).
struct Source {
    enum Kind { Shifted, Gradient, AlongRun } kind;
    int channel = 0, dx = 0, dy = 0, dz = 0;  // Shifted: value at (x + dx, y + dy, z + dz)
    int row = 0;                              // Shifted: the Plan::rows slot of (dy, dz)
    int table = 0;                            // AlongRun: the Plan::run_tables entry
};

// An axis-only input whose axis is constant along a run: folded into the first-layer biases.
struct FixedInput {
    FeatureInput input;
    std::vector<float> weights;  // [hidden_padded], pre-scaled like w1t
};

// The fixed inputs of one axis at every index along it: what they add to each hidden unit's bias,
// so a run looks its biases up instead of evaluating sines and cosines.
struct AxisBias {
    std::int64_t extent = 0;   // voxels along the axis; 0 when no fixed input lies on it
    std::vector<float> table;  // [extent * hidden_padded]: table[i * hidden_padded + h]
};

// Everything about a (spec, weights, volume) triple that does not change from run to run.
struct Plan {
    std::vector<Source> sources;
    std::vector<std::pair<int, int>> rows;  // distinct (dy, dz) the sources read
    int reach_y = 0, reach_z = 0;           // the largest |dy| and |dz| among them
    bool gradient = false;
    std::array<int, 4> gradient_rows{};  // the rows slots of +y, -y, +z, -z
    int hidden_padded = 0;
    std::vector<float> w1t, b1, w2;  // w1t: the sources before the AlongRun ones only
    float b2 = 0;
    std::vector<FixedInput> fixed;
    std::array<AxisBias, 3> axis_bias;  // the fixed inputs tabulated per axis
    // The axis-only inputs along the run at each index along it: empty; the values of the one
    // such input; or, with two or more, one table per padded hidden unit (unit_tables of them):
    // their sum times their weights for that unit (pre-scaled like w1t).
    std::vector<std::vector<float>> run_tables;
    int unit_tables = 0;
    PositionBox box;  // the weights' own: positions are clamped into it (all of the above)

    // Sources that take a multiply-add per hidden unit (the rest are per-unit tables).
    int weighted_inputs() const { return static_cast<int>(sources.size()) - unit_tables; }
};

// Throws std::invalid_argument naming the mismatch of spec, weights, volume and output size.
void check_classify_inputs(const Volume& volume, const FeatureSpec& spec, const WeightSet& weights,
                           std::size_t out_size, std::size_t expected);

// run_axis 0: runs along x (rows); 1: along y (columns).
Plan make_plan(const Volume& volume, const FeatureSpec& spec, const WeightSet& weights,
               int run_axis = 0);

// The first-layer biases of a run whose voxel sits at normalised positions `at` along the axes
// constant along it (the run axis's entry is not read). A position that is
// normalised_position(i, n) of a voxel index i, as the workspaces pass, reads the axis's table.
void fold_fixed_inputs(const Plan& plan, const std::array<float, 3>& at, std::vector<float>& b1);

// Best resolved to the widest kernel this CPU runs; throws for an explicit one it cannot.
Kernel resolve_kernel(Kernel kernel);

// The network over `count` voxels whose varying inputs are `inputs` (Plan::sources order).
void evaluate_run(const Plan& plan, std::span<const float* const> inputs,
                  const std::vector<float>& b1, std::int64_t count, float* out, Kernel kernel);

}  // namespace volpaint::detail
