#pragma once
// The NIfTI-1 header: parsed from and encoded to its 348 bytes, in either byte order. Kept apart
// from the voxel reader so the fuzz target can drive the parser alone.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/volume/volume.h"

namespace volpaint {

inline constexpr std::size_t kNiftiHeaderBytes = 348;
inline constexpr std::size_t kNiftiSingleFileOffset = 352;  // header + 4-byte extension flag

struct NiftiHeader {
    bool swapped = false;     // file byte order differs from this machine's
    bool single_file = true;  // magic "n+1" (.nii) rather than "ni1" (.hdr/.img)
    std::array<std::int16_t, 8> dim{};
    std::int16_t datatype = 0;
    std::int16_t bitpix = 0;
    std::array<float, 8> pixdim{};
    float vox_offset = 0;
    float scl_slope = 0, scl_inter = 0;
    Orientation orientation;
    std::string descrip;
    std::int16_t intent_code = 0;  // kNiftiIntentLabel for label maps
    std::string intent_name;

    static constexpr std::int16_t kNiftiIntentLabel = 1002;  // NIFTI_INTENT_LABEL

    Dims dims() const { return {dim[1], dim[2], dim[3]}; }
};

// Parses and validates (sizeof_hdr, magic, dims, datatype code, bitpix, vox_offset). `name` is
// the file named in errors. Throws VolumeError.
NiftiHeader parse_nifti_header(std::span<const std::uint8_t> bytes, const std::string& name);

// The NIfTI datatype code of a DataType, and back (the latter throws VolumeError for codes
// volpaint does not read, naming the code).
std::int16_t nifti_code(DataType type);
DataType data_type_from_nifti(std::int16_t code, const std::string& name);

// 348 header bytes in the requested byte order.
std::vector<std::uint8_t> encode_nifti_header(const NiftiHeader& header, bool big_endian);

}  // namespace volpaint
