#pragma once
// Where a voxel is in the world: NIfTI's rules (the sform when its code is set, else the qform's
// quaternion, offset and pixel sizes, else the spacing alone), in millimetres, RAS+ as NIfTI
// defines it. The slicers' cursor readout and anything that must agree with other tools use it.
#include <array>
#include <cstdint>

#include "common/volume/volume.h"

namespace volpaint {

using AffineRows = std::array<std::array<double, 4>, 3>;  // world = M * (i, j, k, 1)

AffineRows voxel_to_world(const Volume& volume);
std::array<double, 3> world_of(const AffineRows& m, double i, double j, double k);

}  // namespace volpaint
