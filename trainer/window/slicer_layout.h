#pragma once
// Where the slicers go in the space right of the panel: the grid (columns x rows) that shows
// every slicer's image largest. A wide window gets a row of three, a tall one a column, a
// square-ish one 2 x 2 (the fourth cell free for the 3-D pane); nothing is hard-coded per size.
#include <array>

#include <imgui.h>

#include "common/volume/volume.h"

namespace volpaint {

struct SlicerGrid {
    int columns = 1, rows = 1;
    ImVec2 cell;  // each cell's size
};

// `content_aspect`: width / height of what one cell shows (about 2.2 for a slice beside its
// classification, 1.1 for one image). `count` >= 1 cells.
SlicerGrid choose_slicer_grid(ImVec2 area, int count, float content_aspect);

// Which slicers get a cell, by the voxel axis each slices along: one across a one-voxel axis
// would show a one-voxel strip, so a single-slice volume (one DICOM image, a one-page TIFF) gets
// the one slicer that shows its plane. All three where none would be left (a line of voxels).
std::array<bool, 3> slicers_to_show(const Dims& dims);

}  // namespace volpaint
