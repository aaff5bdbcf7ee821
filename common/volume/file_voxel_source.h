#pragma once
// A VoxelSource over voxels stored uncompressed in a file (voxel_file_layout.h): each read copies
// the box's voxels straight out of the file (mapped, or with pread), byte-swapped as needed, so
// a volume larger than memory is read only where it is looked at. Unless told to keep the file's
// axes it presents the grid load_volume gives (reorient.h): the axis swaps and flips that
// reordering to RAS makes are made here, per read, on the file offsets.
#include <array>
#include <cstdint>
#include <memory>

#include "common/volume/stored_file.h"
#include "common/volume/voxel_file_layout.h"
#include "common/volume/voxel_source.h"

namespace volpaint {

class FileVoxelSource final : public VoxelSource {
  public:
    // Throws VolumeError naming the file when it holds fewer bytes than the layout needs.
    FileVoxelSource(const VoxelFileLayout& file, bool keep_file_axes,
                    FileAccess access = FileAccess::Mapped);

    const SourceLayout& layout() const override { return layout_; }
    void read(int level, const VoxelBox& box, std::span<std::byte> out) const override;
    std::string name() const override { return name_; }

  private:
    SourceLayout layout_;
    std::string name_;
    std::unique_ptr<StoredFile> file_;
    std::uint64_t offset_ = 0;
    bool swapped_ = false;
    // File voxel index of the presented voxel (x, y, z) = base_ + x*step_[0] + y*step_[1] +
    // z*step_[2].
    std::int64_t base_ = 0;
    std::array<std::int64_t, 3> step_{};
};

}  // namespace volpaint
