#pragma once
// What a volume export reads, taken from the engine at once: the volume, the spec and each
// material's style and newest weights. Exports run on a worker while the user goes on painting
// and training, so they read this, never the engine, which belongs to the UI thread. Nothing is
// copied: the volume and the weight sets never change once made.
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "common/features/feature_spec.h"
#include "common/learning/weight_set.h"
#include "common/paint/material.h"
#include "common/volume/volume.h"

namespace volpaint {

class Engine;

struct ExportMaterial {
    MaterialStyle style;
    std::shared_ptr<const WeightSet> weights;  // null: not trained yet, nothing to export
};

struct ExportSource {
    std::shared_ptr<const Volume> volume;
    FeatureSpec spec;
    std::vector<ExportMaterial> materials;  // frozen first, live last, as in the engine
};

ExportSource export_source(const Engine& engine);

// The fraction of a classification done, on the classifying thread; it may throw to stop.
using ClassifyProgress = std::function<void(double fraction)>;

// Probability of material `m` at every voxel (it must have weights), classified a slab of z
// planes at a time so that a long classification reports progress and can be stopped.
std::vector<float> classify_material(const ExportSource& source, std::size_t m,
                                     const ClassifyProgress& progress = {});

}  // namespace volpaint
