#pragma once
// An existing mask or label map (a previous segmentation, an atlas region) as paint: disks on
// the three slices through the region's centre, one per axis, the way the bundled and corpus
// strokes are painted: K disks wholly inside the region (material) and K wholly outside it,
// half of those within 10 voxels of its border (not material). Subsampled to a few strokes'
// worth rather than taken whole: strokes are what sessions store and undo takes back, a few
// disks per class train as well as the corpus bench shows, and a whole mask would be millions
// of samples the training loop must wade through at every epoch.
#include <cstdint>
#include <string>
#include <vector>

#include "common/paint/strokes.h"
#include "common/volume/volume.h"
#include "common/volume/volume_io.h"

namespace volpaint {

struct MaskPaintOptions {
    int label = 0;  // the region: voxels of this value (at most 255 here); 0: every non-zero one
    int disks_per_slice = 10;
    double radius = 4;
    std::uint64_t seed = 0;
};

// "mask.nii.gz" or "labels.nii.gz:17" (the region is label 17). Throws std::invalid_argument.
std::pair<std::string, int> parse_mask_source(const std::string& text);

// The strokes, material first. Throws std::invalid_argument naming `name` when the region is
// empty or leaves no room for a disk of the radius inside or outside it.
std::vector<Stroke> strokes_from_mask(const LabelVolume& mask, const MaskPaintOptions& options,
                                      const std::string& name);

// --paint-from MASK[:label]: the mask loaded (on the volume's grid, else refused naming both
// grids), its region turned into strokes with the default options; says what it painted.
std::vector<Stroke> strokes_from_mask_file(const std::string& source, const Dims& volume_dims,
                                           const LoadOptions& load);

}  // namespace volpaint
