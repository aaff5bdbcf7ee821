#pragma once
// Converting stored voxels (any supported datatype, either byte order) to and from float32.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/volume/volume.h"

namespace volpaint {

// Decodes `count` voxels of `type` into out (3 floats per voxel for RGB24), applying
// value * slope + inter when slope is non-zero (never for RGB24, as NIfTI specifies).
void decode_voxels(std::span<const std::uint8_t> bytes, DataType type, bool swapped, float slope,
                   float inter, std::span<float> out);

// The stored values of `type` (host byte order, 4 bytes or fewer; RGB24 as its bytes) fill the
// start of `values`' memory, one per float; turns them into those floats in place, from the last
// to the first so none is overwritten before it is read. A reader that fills the volume's own
// buffer this way never holds a second copy. Throws std::invalid_argument for Float64.
void widen_in_place(DataType type, std::span<float> values);

// Encodes float voxels as `type` (rounded and clamped to the type's range for integer types).
std::vector<std::uint8_t> encode_voxels(std::span<const float> values, DataType type, bool swapped);

// Counts NaN/Inf values, then applies the policy of LoadOptions (replace with the finite minimum,
// or throw naming `path`). Fills source.original_min/max.
void apply_nonfinite_policy(Volume& volume, bool reject, const std::string& path);

}  // namespace volpaint
