#pragma once
// How the grid a file source presents (load_volume's, reordered to RAS unless the file's own axes
// are kept: reorient.h) maps onto the voxels as the file stores them: presented voxel (x, y, z)
// is file voxel base + x * step[0] + y * step[1] + z * step[2]. And the byte swap of a file
// stored in the other byte order: both file sources (file_voxel_source.h,
// streamed_nifti_source.h) present the file alike through these.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "common/volume/voxel_file_layout.h"

namespace volpaint {

struct FileAxes {
    std::int64_t base = 0;
    std::array<std::int64_t, 3> step{};
    Dims dims;  // presented
    Spacing spacing;
    Orientation orientation;
    // The presented axis the file's planes (its slowest axis) run along, and whether backwards:
    // the order a reader going through the file front to back meets the presented slabs in.
    int plane_axis = 2;
    bool planes_descending = false;
    std::int64_t index(std::int64_t x, std::int64_t y, std::int64_t z) const {
        return base + x * step[0] + y * step[1] + z * step[2];
    }
};

FileAxes file_axes(const VoxelFileLayout& file, bool keep_file_axes);

// Swaps the bytes of each `element`-byte value in place.
void swap_elements(std::span<std::byte> bytes, std::size_t element);

}  // namespace volpaint
