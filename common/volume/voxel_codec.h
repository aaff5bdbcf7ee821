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

// How a volume holds voxels a file stores as `file_type` with NIfTI's (slope, inter): the file's
// type and map where a Volume keeps that type, else float32 values with the identity map (as for
// a float32 file the map scales: the map is applied once, when decoding).
struct KeptLayout {
    DataType type;
    ValueMap map;
};
KeptLayout kept_layout(DataType file_type, float slope, float inter);

// Appends the voxels of `file_type` in `bytes` to `out` as kept_layout(file_type, slope, inter)
// holds them: the stored values in host byte order, or their float32 values.
void append_kept(std::span<const std::uint8_t> bytes, DataType file_type, bool swapped, float slope,
                 float inter, std::vector<std::byte>& out);

// A volume of the voxels of `file_type` (unscaled) in `bytes`, taking the buffer itself where the
// volume keeps that type (byte-swapped in place if asked), else decoding them to float32.
Volume volume_of_bytes(Dims dims, int channels, Spacing spacing, DataType file_type, bool swapped,
                       std::vector<std::byte> bytes);

// The same volume stored as `type` (its values exact in that type, as for voxels an ITK series
// reader widened to float); the volume itself where type is Float32.
Volume narrowed_to(Volume volume, DataType type);

// Encodes float voxels as `type` (rounded and clamped to the type's range for integer types).
std::vector<std::uint8_t> encode_voxels(std::span<const float> values, DataType type, bool swapped);

// The volume's values encoded as `type`: its stored bytes themselves (byte-swapped if asked)
// where it is stored as `type` with the identity map.
std::vector<std::uint8_t> encode_volume(const Volume& volume, DataType type, bool swapped);

// Counts NaN/Inf values, then applies the policy of LoadOptions (replace with the finite minimum,
// or throw naming `path`). Fills source.original_min/max. Stored integers whose map gives NaN or
// Inf are widened to float32 first; others hold none.
void apply_nonfinite_policy(Volume& volume, bool reject, const std::string& path);

}  // namespace volpaint
