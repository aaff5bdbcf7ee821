#pragma once
#include <string>

#include "common/volume/volume.h"

namespace volpaint {

// One human-readable paragraph about a loaded volume: dims, spacing, channels, datatype, range,
// and any NaN/Inf voxels that were replaced.
std::string describe(const Volume& volume);

}  // namespace volpaint
