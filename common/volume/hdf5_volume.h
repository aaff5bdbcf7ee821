#pragma once
// An HDF5, ilastik or BigDataViewer volume loaded whole (level 0) as a Volume, for load_volume:
// what the programs that hold a whole volume read these files with. The voxels come through
// open_hdf5_source box by box into the volume's own buffer, so no second copy is held.
#include <string>

#include "common/volume/volume_io.h"

namespace volpaint {

// Throws VolumeError naming the file (and dataset) and the reason, before allocating when the
// volume passes options' memory limit.
Volume load_hdf5_volume(const std::string& path, const LoadOptions& options);

}  // namespace volpaint
