#pragma once
// The checks a MetaImage file gets before MetaIO reads its voxels: every data file it names
// (one, a LIST or a "%" pattern of slices) must lie in the header's folder (data_file_reference.h),
// be a regular file and hold the bytes its slice needs, and a compressed stream must inflate to
// exactly the voxels' bytes, each refusal naming the header, the data file and the slice. MetaIO
// itself skips a slice it cannot open and leaves short data unfilled, with at most a line on
// stderr.
#include <cstdint>
#include <string>
#include <vector>

namespace volpaint {

struct MetaImageVoxels {
    std::vector<std::int64_t> dims;  // as ITK read them from DimSize
    std::uint64_t voxel_bytes = 0;   // bytes per voxel, all components
    bool binary = true;              // BinaryData; ASCII voxels have no size to check
    std::int64_t header_size = 0;  // HeaderSize: bytes skipped in a data file; -1: data at the end
};

// Throws VolumeError naming `header_path` and the reason.
void check_metaimage_files(const std::string& header_path, const MetaImageVoxels& voxels,
                           bool allow_outside_data_files);

}  // namespace volpaint
