#pragma once
// A volume held in memory with coarser levels made from it (2x2x2 means, pyramid.h) and held
// too: what a trainer serves renderers for a volume it holds whole but that is too big to send
// whole before a first frame, so they start from a coarse level as they do for a file read in
// pieces. The levels take at most a seventh more memory than the volume.
#include <memory>
#include <string>
#include <vector>

#include "common/volume/in_memory_source.h"

namespace volpaint {

class MemoryPyramid final : public VoxelSource {
  public:
    // Levels down to every dim at most kPyramidTop (pyramid_dims).
    explicit MemoryPyramid(std::shared_ptr<const Volume> volume);

    const SourceLayout& layout() const override { return layout_; }
    void read(int level, const VoxelBox& box, std::span<std::byte> out) const override;
    std::string name() const override { return levels_.front().name(); }

  private:
    std::vector<InMemorySource> levels_;  // level 0 is the volume itself
    SourceLayout layout_;
};

}  // namespace volpaint
