#pragma once
// The memory checks every reader makes before it allocates a volume, shared by the NIfTI and raw
// reader and the ITK adapter so a refusal reads the same whatever the format.
#include <cstdint>
#include <string>

#include "common/volume/volume.h"
#include "common/volume/volume_io.h"

namespace volpaint {

// options.max_bytes, or half the physical RAM when it is 0.
std::uint64_t memory_limit_of(const LoadOptions& options);

// Bytes of the voxels as a Volume keeps those a file stores as `file_type` (kept_type: float32 for
// int32, uint32 and float64); throws as below.
std::uint64_t checked_kept_bytes(Dims dims, int channels, DataType file_type, std::uint64_t limit,
                                 const std::string& path);
// Bytes of the float32 copy of dims x channels; throws VolumeError naming `path` when a size is
// not positive, the product overflows, or it passes `limit`.
std::uint64_t checked_float_bytes(Dims dims, int channels, std::uint64_t limit,
                                  const std::string& path);
// The same for the voxels as the file stores them (`value_bytes` a component), which a reader
// that widens them to float32 may hold beside the volume: a double volume needs twice its float
// copy, and the limit counts that.
std::uint64_t checked_stored_bytes(Dims dims, int channels, std::uint64_t value_bytes,
                                   std::uint64_t limit, const std::string& path);

}  // namespace volpaint
