#pragma once
// A VoxelSource over a volume held wholly in memory (level 0 only): what open_source gives for
// the formats read whole (a .nii.gz, DICOM, compressed NRRD or MetaImage) and for volumes made in
// memory (phantoms, a volume received over the wire). Reads copy from the volume; nothing is
// cached in front of it, as it is all resident already.
#include <memory>

#include "common/volume/voxel_source.h"

namespace volpaint {

class InMemorySource final : public VoxelSource {
  public:
    explicit InMemorySource(std::shared_ptr<const Volume> volume);

    const SourceLayout& layout() const override { return layout_; }
    void read(int level, const VoxelBox& box, std::span<std::byte> out) const override;
    std::string name() const override;
    const Volume& volume() const { return *volume_; }
    std::shared_ptr<const Volume> shared_volume() const { return volume_; }

  private:
    std::shared_ptr<const Volume> volume_;
    SourceLayout layout_;
};

}  // namespace volpaint
