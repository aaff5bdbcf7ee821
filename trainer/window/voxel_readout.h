#pragma once
// The line under the slicers that says what is under the cursor: voxel i,j,k, world mm, the
// value, and each material's probability there (through its newest network).
#include <array>
#include <cstdint>
#include <string>

namespace volpaint {

class Engine;
struct SlicePlane;

// "voxel 90,108,90  world 0.0,-17.0,19.0 mm  value 87  brain 0.97  scalp 0.02"; a material
// without weights yet shows "-". Where the volume is read in pieces, from `plane` (the hovered
// slicer's, which holds the voxel) when it is level 0's, else the overview's value marked
// "(coarse)": the window never waits on the disk for a readout.
std::string voxel_readout(const Engine& engine, const std::array<std::int64_t, 3>& voxel,
                          const SlicePlane* plane = nullptr);

}  // namespace volpaint
