#pragma once
// Voxel order as the anatomy runs, not as the file happened to store it. Stroke files, sessions
// and the slicers address voxels by index, so two files of the same scan must present the same
// grid: dcm2niix, for one, writes DICOM rows bottom-up (y flipped, srow_y negative), and Colin27's
// brain strokes then painted mirrored places (Dice 0.973 against the original, 0.999 once the
// strokes were mirrored back). Reorienting is lossless: axes are only swapped and flipped, and the
// voxel-to-world matrix changes with them, so every voxel stays where it was in the world.
#include <optional>

#include "common/volume/orientation.h"
#include "common/volume/volume.h"

namespace volpaint {

// The reordering reorient_to_closest_ras makes, known from the header alone, so a source that
// reads a file in pieces can present the grid load_volume gives: file axis c becomes axis
// order.world[c], reversed when order.negative[c]; dims, spacing and orientation are the new
// grid's.
struct RasReordering {
    AxisCodes order;
    Dims dims;
    Spacing spacing;
    Orientation orientation;
};
// Nullopt when the order is already RAS or the matrix names no clear axis order.
std::optional<RasReordering> closest_ras_reordering(const Orientation& orientation,
                                                    const Spacing& spacing, const Dims& dims);

// Swaps and flips axes so that axis 0 runs closest to +x (right), 1 to +y (anterior), 2 to +z
// (superior) by the volume's voxel-to-world matrix (as FSL's fslreorient2std and nibabel's
// as_closest_canonical do). Returns false, touching nothing, when the order is already that one
// or the matrix names no clear axis order.
bool reorient_to_closest_ras(Volume& volume);

}  // namespace volpaint
