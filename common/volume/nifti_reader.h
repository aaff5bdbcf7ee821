#pragma once
// NIfTI voxels read from a ByteStream (a file, or a buffer, plain or gzip): the header first, then
// exactly the voxel bytes it declares, decoded a slab at a time into the volume. What follows
// them is read only far enough to refuse trailing data, so a small .nii.gz that inflates to
// gigabytes (a gzip bomb, or a 4-D file under a 3-D header) costs what its header declares.
#include <cstdint>
#include <string>
#include <vector>

#include "common/base/byte_stream.h"
#include "common/volume/nifti_header.h"
#include "common/volume/volume.h"
#include "common/volume/volume_io.h"

namespace volpaint {

// Bytes of header extensions (between the header and vox_offset) read and dropped at most.
inline constexpr std::uint64_t kNiftiMaxExtensionBytes = std::uint64_t{64} << 20;
// Bytes allowed after the declared voxels before the file is refused as trailing data.
inline constexpr std::uint64_t kNiftiTrailingSlack = std::uint64_t{1} << 20;

// The header's bytes from the start of `in`: NIfTI-1's 348, or NIfTI-2's 540 when its sizeof_hdr
// says so (fewer when the stream ends first; parse_nifti_header names that).
std::vector<std::uint8_t> read_nifti_header_bytes(ByteStream& in);

// The voxels `header` declares, from `data` (positioned after the header for a single file, at
// its start for a pair's .img). `header_path` names the volume's source. Throws VolumeError
// naming data's file: truncated, trailing data past kNiftiTrailingSlack, extensions past
// kNiftiMaxExtensionBytes, over the memory limit, or NaN voxels under the reject policy.
Volume read_nifti_voxels(const NiftiHeader& header, ByteStream& data,
                         const std::string& header_path, const LoadOptions& options);

}  // namespace volpaint
