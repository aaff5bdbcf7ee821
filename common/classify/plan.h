#pragma once
// The CPU classifier's plan: what a (spec, weights, volume) triple makes of FeatureSpec::inputs()
// for runs of voxels along x (rows) or y (columns): the varying inputs and where each comes from,
// the rows they read, and the axis-only inputs that are constant along a run and folded into the
// first-layer biases. Shared by the row and column workspaces; internal to classification.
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
    PositionBox box;  // the weights' own: positions are clamped into it (both of the above)
};

// Throws std::invalid_argument naming the mismatch of spec, weights, volume and output size.
void check_classify_inputs(const Volume& volume, const FeatureSpec& spec, const WeightSet& weights,
                           std::size_t out_size, std::size_t expected);

// run_axis 0: runs along x (rows); 1: along y (columns).
Plan make_plan(const Volume& volume, const FeatureSpec& spec, const WeightSet& weights,
               int run_axis = 0);

// The first-layer biases of a run whose voxel sits at normalised positions `at` along the axes
// constant along it (the run axis's entry is not read).
void fold_fixed_inputs(const Plan& plan, const std::array<float, 3>& at, std::vector<float>& b1);

// Best resolved to the widest kernel this CPU runs; throws for an explicit one it cannot.
Kernel resolve_kernel(Kernel kernel);

// The network over `count` voxels whose varying inputs are `inputs` (Plan::sources order).
void evaluate_run(const Plan& plan, std::span<const float* const> inputs,
                  const std::vector<float>& b1, std::int64_t count, float* out, Kernel kernel);

}  // namespace volpaint::detail
