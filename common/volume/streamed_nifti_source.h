#pragma once
// A gzip NIfTI (.nii.gz, or a .hdr with its .img.gz) read front to back: a deflate stream has no
// way in but its start, so this source holds a window of the file's planes, inflated in order,
// and a read of planes past the window inflates on to them (those before it start the stream
// over). Read in slabs along plane_axis() in the planes' direction (write_bdv's slab order),
// a whole file is inflated once and at most one slab of planes is held: what converting a
// .nii.gz larger than memory takes. The grid, spacing, orientation and values are load_volume's
// (reordered to RAS as file_voxel_source.h does, unless the file's axes are kept).
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "common/base/byte_stream.h"
#include "common/volume/file_axes.h"
#include "common/volume/voxel_file_layout.h"
#include "common/volume/voxel_source.h"

namespace volpaint {

class StreamedNiftiSource final : public VoxelSource {
  public:
    // Throws VolumeError naming the file when it is not a NIfTI volpaint reads in pieces.
    explicit StreamedNiftiSource(const std::string& path, bool keep_file_axes = false);

    const SourceLayout& layout() const override { return layout_; }
    // The window becomes the file planes the box spans (a brick: kBrickEdge planes). Throws
    // VolumeError naming the file when its stream ends before them or is corrupt.
    void read(int level, const VoxelBox& box, std::span<std::byte> out) const override;
    std::string name() const override { return file_.name; }

    // The presented axis the file's planes run along, and whether backwards (file_axes.h).
    int plane_axis() const { return axes_.plane_axis; }
    bool planes_descending() const { return axes_.planes_descending; }
    // How often the stream was started over (once for the first read): a test's count.
    int stream_starts() const;

  private:
    void cover(std::int64_t first, std::int64_t last) const;
    void restart() const;

    VoxelFileLayout file_;
    FileAxes axes_;
    SourceLayout layout_;
    std::int64_t plane_bytes_ = 0, planes_ = 0;

    mutable std::mutex mutex_;
    mutable std::optional<ByteStream> stream_;
    mutable std::int64_t next_plane_ = 0;  // the stream's position, in file planes
    mutable std::int64_t window_first_ = 0, window_planes_ = 0;
    mutable std::vector<std::byte> window_;
    mutable int starts_ = 0;
};

}  // namespace volpaint
