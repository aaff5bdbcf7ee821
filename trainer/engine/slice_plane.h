#pragma once
// The voxels a slicer shows of the plane normal to `axis` at `index`: level 0's plane with the
// features' reach around it (a window placed in the grid, volume_window.h), or, while that is
// being read, the overview's nearest plane, shown coarser. Where the volume is held whole, its
// full plane is the volume itself and costs nothing.
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <utility>

#include "common/features/feature_spec.h"
#include "common/learning/weight_set.h"
#include "trainer/engine/engine_volume.h"
#include "trainer/engine/slice_image.h"

namespace volpaint {

struct SlicePlane {
    int axis = 2;
    std::int64_t index = 0;                // in level 0's grid
    std::shared_ptr<const Volume> voxels;  // the window, the overview or the held volume
    std::int64_t local_index = 0;          // the plane within `voxels`
    std::array<int, 3> factor{1, 1, 1};    // level-0 voxels per voxel of `voxels`
    // Of a level-0 plane read in pieces, every `stride`-th voxel along its two axes makes its
    // picture: as many as the slicer's pane shows (a 2048^2 plane in a 300-pixel pane needs a
    // 512^2 picture, not 4M pixels classified and uploaded at each new weight set). Each is
    // level 0's own voxel, classified with level 0's features; 1 when zoomed in enough.
    int stride = 1;
    bool full_resolution() const { return factor == std::array<int, 3>{1, 1, 1}; }
    bool shows(int a, std::int64_t i) const { return voxels && axis == a && index == i; }
};

// Level 0's plane: reads it (with `reach` voxels of features around it) where not held.
SlicePlane full_plane(const EngineVolume& volume, int axis, std::int64_t index, std::int64_t reach);
// The overview's plane nearest to level 0's `index`: never reads.
SlicePlane overview_plane(const EngineVolume& volume, int axis, std::int64_t index);

// The plane's picture size (its slice of `voxels`: level 0's slice, or the overview's) and the
// level-0 voxels per picture pixel along its two axes (u, v as classify_slice lays them out).
std::array<std::int64_t, 2> picture_size(const SlicePlane& plane);
std::array<int, 2> picture_factor(const SlicePlane& plane);
// A grid one voxel thick whose slice normal to the plane's axis is picture_size: what
// probability_slice lays a picture's probabilities out by.
Dims picture_dims(const SlicePlane& plane);

// The grey picture of the plane at picture_size: a coarse plane's stays small (a texture
// magnifies it for free; magnifying a 256^2 overview plane to 2048^2 on the CPU cost a wheel
// step 50 ms).
RgbImage grey_plane(const SlicePlane& plane, std::pair<float, float> range);

// The stride a slicer showing `extent` voxels across `pixels` screen pixels uses: the most that
// leaves at least one picture pixel per screen pixel.
int picture_stride(std::int64_t extent, float pixels);

// Probabilities of the picture's voxels (picture_size, classify_slice layout): the whole slice
// through classify_slice at stride 1, else each sampled voxel through the reference network.
void classify_picture(const SlicePlane& plane, const FeatureSpec& spec, const WeightSet& weights,
                      std::span<float> out);

}  // namespace volpaint
