#pragma once
// The trainer without a window: stroke scripts in, trained materials, tables and files out. A
// stable command line that scripts and integration tests drive (see volpaint-trainer --help).
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/features/feature_spec.h"
#include "common/learning/network_trainer.h"
#include "common/volume/volume_io.h"
#include "trainer/corrective/simulated_user.h"

namespace volpaint {

class Engine;

struct HeadlessOptions {
    std::string volume;
    LoadOptions load;  // memory limit and NaN/Inf policy
    std::vector<std::string> strokes;
    std::string paint_from;  // MASK[:label]: the first material's paint from a mask's region
    FeatureSpec spec = FeatureSpec::recommended_scalar();
    TrainingOptions training;
    double train_seconds = 3.0;    // per material
    double sample_interval = 0.1;  // seconds of training between rows of the error table
    std::string ground_truth;      // mask of the first material (voxels > 0)
    std::string error_csv;
    std::string export_probability;  // NIfTI; more materials add "-<name>" before the extension
    std::string export_labels;       // uint8 NIfTI: 0 none, k = material k (highest p >= 0.5)
    std::string export_slices;       // folder for PNGs
    std::string export_weights;      // volpaint-weights/1 JSON (the renderer's --weights)
    std::string export_mesh;         // each material's surface, .stl or .obj
    // The corrective loop: after the strokes' training, this many rounds of a simulated user
    // painting where the classification is wrong (it needs ground_truth and one material), each
    // followed by round_seconds of training from the current weights.
    int simulate_rounds = 0;
    double round_seconds = 1.0;
    SimulatedUserOptions simulated_user;
};

// Called each time the live material's weights change (the server publishes from it) and once a
// material is frozen; returning false stops training early.
using WeightsListener = std::function<void(const Engine&)>;

// Runs the whole headless job; throws with a clear message on bad input. Returns the engine so
// --serve can keep serving its final weights.
std::unique_ptr<Engine> run_headless(const HeadlessOptions& options,
                                     const WeightsListener& listener);

}  // namespace volpaint
