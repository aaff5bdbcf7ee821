#pragma once
// "X,Y,Z" as a voxel size, for the programs' --spacing (a TIFF stack carries none).
#include <string>

#include "common/volume/volume.h"

namespace volpaint {

// Three positive numbers; throws std::invalid_argument naming the text otherwise.
Spacing parse_spacing(const std::string& text);

}  // namespace volpaint
