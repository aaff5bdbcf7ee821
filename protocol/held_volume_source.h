#pragma once
// The trainer's whole in-memory float32 volume as a one-level VoxelSource, so the brick messages
// can serve it today (Server::set_volume installs it). A source with the volume's stored type and
// its pyramid (the trainer's brick cache) replaces it through Server::set_source.
#include <memory>

#include "common/volume/voxel_source.h"

namespace volpaint::protocol {

class HeldVolumeSource final : public VoxelSource {
  public:
    explicit HeldVolumeSource(std::shared_ptr<const Volume> volume);
    const SourceLayout& layout() const override { return layout_; }
    void read(int level, const VoxelBox& box, std::span<std::byte> out) const override;
    std::string name() const override;

  private:
    std::shared_ptr<const Volume> volume_;
    SourceLayout layout_;
};

}  // namespace volpaint::protocol
