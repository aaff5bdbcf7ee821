#pragma once
// The NIfTI header: NIfTI-1's 348 bytes (parsed and encoded) and NIfTI-2's 540 (parsed), in either
// byte order. Kept apart from the voxel reader so the fuzz target can drive the parser alone.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/volume/volume.h"

namespace volpaint {

inline constexpr std::size_t kNiftiHeaderBytes = 348;
inline constexpr std::size_t kNiftiSingleFileOffset = 352;  // header + 4-byte extension flag
inline constexpr std::size_t kNifti2HeaderBytes = 540;
inline constexpr std::size_t kNifti2SingleFileOffset = 544;

struct NiftiHeader {
    bool swapped = false;     // file byte order differs from this machine's
    bool single_file = true;  // magic "n+1" / "n+2" (.nii) rather than "ni1" / "ni2" (.hdr/.img)
    int version = 1;          // NIfTI-1 or NIfTI-2 (64-bit sizes, double fields)
    std::array<std::int64_t, 8> dim{};
    std::int16_t datatype = 0;
    std::int16_t bitpix = 0;
    std::array<float, 8> pixdim{};
    double vox_offset = 0;
    float scl_slope = 0, scl_inter = 0;
    Orientation orientation;
    std::string descrip;
    std::int16_t intent_code = 0;  // kNiftiIntentLabel for label maps
    std::string intent_name;

    static constexpr std::int16_t kNiftiIntentLabel = 1002;  // NIFTI_INTENT_LABEL

    Dims dims() const { return {dim[1], dim[2], dim[3]}; }
};

// Parses and validates either version (sizeof_hdr, magic, dims, datatype code, bitpix,
// vox_offset). `name` is the file named in errors. Throws VolumeError.
NiftiHeader parse_nifti_header(std::span<const std::uint8_t> bytes, const std::string& name);

// pixdim[1..3], each one that is not a positive number read as 1.
Spacing nifti_spacing(const NiftiHeader& header);

// An Analyze 7.5 header: NIfTI-1's 348 bytes without its "n+1" / "ni1" magic. load_volume reads
// these through ITK, whose reader knows Analyze's orientation conventions.
bool is_analyze_header(std::span<const std::uint8_t> bytes);

// The NIfTI datatype code of a DataType, and back (the latter throws VolumeError for codes
// volpaint does not read, naming the code).
std::int16_t nifti_code(DataType type);
DataType data_type_from_nifti(std::int16_t code, const std::string& name);

// 348 NIfTI-1 header bytes in the requested byte order (dims must fit 16 bits).
std::vector<std::uint8_t> encode_nifti_header(const NiftiHeader& header, bool big_endian);

}  // namespace volpaint
