#pragma once
// Where to paint next, from what the trainer alone knows (no ground truth): voxels whose
// probability is near 0.5, where a differently seeded network disagrees, far from any paint,
// but near where the material could be (its probable region, p >= 0.5, or its own paint).
// Slices are ranked by the sum of that score, spots within a slice by connected regions of
// high score, each spot at the point of its region farthest from the region's border.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "common/paint/paint_layer.h"
#include "common/volume/volume.h"

namespace volpaint {

struct Suggestion {
    int axis = 2;                         // the slice normal to this axis...
    std::array<std::int64_t, 3> voxel{};  // ...through this voxel (voxel[axis] is the slice)
    double score = 0;                     // the region's summed score: higher first
};

struct SuggestionOptions {
    // Paint within about this many voxels already answers a voxel's question: its score fades
    // to `near_paint_share` at the paint and is whole from this distance on.
    float paint_reach = 16;
    float near_paint_share = 0.2f;
    // Only voxels within this many voxels of where the material could be (p >= 0.5 or its
    // material paint) score: whole at it, fading to nothing at this distance.
    float material_reach = 12;
    int spots_per_slice = 4;
    // Pixels of a slice scoring at least this share of the slice's best form the regions.
    float region_share = 0.5f;
};

// Per voxel in [0, 1]: max(1 - |2p - 1|, |p - q|) squared, times the paint-distance factor,
// times the nearness to the material (0 beyond material_reach; 0 everywhere when nothing is
// predicted and nothing painted material). `second` (q) may be empty (no second opinion yet).
std::vector<float> suggestion_scores(std::span<const float> p, std::span<const float> second,
                                     const PaintLayer& paint, const SuggestionOptions& options);

// One slice per axis, the one with the highest summed score among slices that cut the
// predicted material's (p >= 0.5) bounding box (the whole axis when nothing is predicted), and
// on each the spots_per_slice heaviest regions; all ranked best first.
std::vector<Suggestion> rank_suggestions(std::span<const float> scores, std::span<const float> p,
                                         Dims dims, const SuggestionOptions& options);

}  // namespace volpaint
