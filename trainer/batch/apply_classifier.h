#pragma once
// Batch mode, as ilastik's: a classifier saved with --export-weights applied to another volume,
// headless, with the same exports a painting session writes. A volume whose voxels take more than
// the memory budget and that is read in place (uncompressed files, HDF5) is classified and
// written a slab of planes at a time through windows, never held whole (no mesh export then). Refused, naming the file and the
// reason, when the weights cannot read that volume: no feature spec in the file, another
// channel count, neighbours or a gradient the volume is too small for.
#include <string>

#include "common/volume/volume_io.h"

namespace volpaint {

struct ApplyOptions {
    std::string weights;  // volpaint-weights/1 JSON
    std::string volume;
    LoadOptions load;
    std::string export_probability, export_labels, export_mesh;  // at least one
};

void apply_classifier(const ApplyOptions& options);

}  // namespace volpaint
