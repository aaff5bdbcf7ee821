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
#include "common/volume/voxel_source.h"

namespace volpaint {

class Engine;

struct ExportMaterial {
    MaterialStyle style;
    std::shared_ptr<const WeightSet> weights;  // null: not trained yet, nothing to export
};

// Either the volume held whole, or (volume null) a source read a slab of planes at a time through
// windows (common/volume/volume_window.h): a volume too big to hold exports the same voxels.
struct ExportSource {
    std::shared_ptr<const Volume> volume;
    std::shared_ptr<const VoxelSource> voxels;  // when volume is null
    FeatureSpec spec;
    std::vector<ExportMaterial> materials;  // frozen first, live last, as in the engine
};

ExportSource export_source(const Engine& engine);

// The grid, spacing and orientation of what is exported.
Dims export_dims(const ExportSource& source);
Spacing export_spacing(const ExportSource& source);
Orientation export_orientation(const ExportSource& source);

// The voxels that planes [first, last) and the features' reach around them need: the volume
// itself, or a window read from the source; `origin` is the grid plane of its first plane.
struct ExportPlanes {
    std::shared_ptr<const Volume> held;
    Volume window;
    std::int64_t origin = 0;
    const Volume& volume() const { return held ? *held : window; }
};
ExportPlanes export_planes(const ExportSource& source, std::int64_t first, std::int64_t last);

// Probability of weights `w` over grid planes [first, last), which `planes` must hold.
void classify_export_planes(const ExportSource& source, const ExportPlanes& planes,
                            const WeightSet& w, std::int64_t first, std::int64_t last,
                            std::span<float> out);

// The windows of a source streamed from the first plane to the last in slabs of a writer's
// choosing: each window holds a brick's height of planes (a chunked file's chunk), read once and
// kept while the slabs asked for lie in it, so a writer's thin slabs do not read every chunk
// many times over.
class PlaneWindows {
  public:
    explicit PlaneWindows(const ExportSource& source) : source_(source) {}
    const ExportPlanes& covering(std::int64_t first, std::int64_t last);

  private:
    const ExportSource& source_;
    ExportPlanes planes_;
    std::int64_t lo_ = 0, hi_ = 0;  // the grid planes it classifies
};

// The fraction of a classification done, on the classifying thread; it may throw to stop.
using ClassifyProgress = std::function<void(double fraction)>;

// Probability of material `m` at every voxel (it must have weights), classified a slab of z
// planes at a time so that a long classification reports progress and can be stopped.
std::vector<float> classify_material(const ExportSource& source, std::size_t m,
                                     const ClassifyProgress& progress = {});

}  // namespace volpaint
