#include "renderer/streamed_source.h"

namespace volpaint {

std::vector<BrickKey> bricks_under(const SourceLayout& layout, int level, const VoxelBox& box) {
    std::vector<BrickKey> out;
    if (box.empty()) return out;
    const BrickGrid g(layout.levels.at(std::size_t(level)).dims);
    const auto first = g.brick_of(box.lo[0], box.lo[1], box.lo[2]);
    const auto last = g.brick_of(box.hi[0] - 1, box.hi[1] - 1, box.hi[2] - 1);
    for (auto z = first[2]; z <= last[2]; ++z)
        for (auto y = first[1]; y <= last[1]; ++y)
            for (auto x = first[0]; x <= last[0]; ++x) out.push_back({level, {x, y, z}});
    return out;
}

}  // namespace volpaint
