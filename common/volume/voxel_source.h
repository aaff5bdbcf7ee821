#pragma once
// A volume read in pieces. Every consumer that does not need the whole volume at once (slicers,
// the features of painted voxels, classification, export, the renderer's upload, the volume
// server) reads boxes of stored voxels through this interface; a memory-mapped file, a chunked
// HDF5 dataset, a TIFF stack and a volume held wholly in memory are its implementations, and the
// brick cache (brick_cache.h) sits in front of the ones that read from disk.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/volume/value_map.h"
#include "common/volume/volume.h"

namespace volpaint {

// Voxels [lo, hi) along x, y and z of one level.
struct VoxelBox {
    std::array<std::int64_t, 3> lo{}, hi{};
    std::int64_t count() const { return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]); }
    bool empty() const { return hi[0] <= lo[0] || hi[1] <= lo[1] || hi[2] <= lo[2]; }
    bool operator==(const VoxelBox&) const = default;
};

// One resolution level: level 0 is the full volume; level k's voxel covers `factor` voxels of
// level 0 along each axis (BigDataViewer's "resolutions").
struct SourceLevel {
    Dims dims;
    std::array<int, 3> factor{1, 1, 1};
    std::array<int, 3> chunk{64, 64,
                             64};  // the file's own chunk shape (reads aligned to it pay least)
};

// What a source holds, known before any voxel is read.
struct SourceLayout {
    DataType type = DataType::Float32;  // uint8, int8, int16, uint16, float32 or rgb24
    int channels = 1;                   // 3 for rgb24
    Spacing spacing;
    Orientation orientation;
    ValueMap map;                     // stored -> value (rgb24: identity)
    std::vector<SourceLevel> levels;  // at least level 0
    const Dims& dims() const { return levels.front().dims; }
};

// Bytes of one channel of one voxel as stored: 1 for rgb24's channels.
std::size_t element_bytes(DataType type);
// Bytes of one voxel, all channels.
std::size_t voxel_bytes(const SourceLayout& layout);

class VoxelSource {
  public:
    virtual ~VoxelSource() = default;
    virtual const SourceLayout& layout() const = 0;
    // Copies the stored voxels of `box` at `level` into `out` (channel fastest, then x, y, z; host
    // byte order): out.size() == box.count() * voxel_bytes(layout()). The box lies inside the
    // level. Safe to call from several threads at once. Throws VolumeError naming the file (and
    // the dataset, where the file holds several) and the reason when the bytes cannot be read.
    virtual void read(int level, const VoxelBox& box, std::span<std::byte> out) const = 0;
    // The file and, where it holds several, the dataset: how errors and logs name the source.
    virtual std::string name() const = 0;
};

}  // namespace volpaint
