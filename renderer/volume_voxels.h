#pragma once
// The renderer's view of a volume it holds in memory as a VoxelSource (float32, level 0 only), so
// that the bricked path reads every brick the one way it reads a file, a cache or a trainer.
#include <memory>
#include <string>

#include "common/volume/voxel_source.h"

namespace volpaint {

class VolumeVoxels : public VoxelSource {
  public:
    explicit VolumeVoxels(std::shared_ptr<const Volume> volume);
    const SourceLayout& layout() const override { return layout_; }
    void read(int level, const VoxelBox& box, std::span<std::byte> out) const override;
    std::string name() const override { return "the renderer's volume"; }

  private:
    std::shared_ptr<const Volume> volume_;
    SourceLayout layout_;
};

}  // namespace volpaint
