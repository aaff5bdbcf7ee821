#include "common/volume/read_checks.h"

#include <stdexcept>

namespace volpaint {

namespace {

std::string describe(const VoxelBox& box) {
    std::string text = "[";
    for (int a = 0; a < 3; ++a)
        text += (a ? ", " : "") + std::to_string(box.lo[a]) + ".." + std::to_string(box.hi[a]);
    return text + ")";
}

}  // namespace

void check_box(const SourceLayout& layout, int level, const VoxelBox& box,
               const std::string& source_name) {
    if (level < 0 || static_cast<std::size_t>(level) >= layout.levels.size())
        throw std::out_of_range(source_name + ": no level " + std::to_string(level) + " (it has " +
                                std::to_string(layout.levels.size()) + ")");
    const Dims& d = layout.levels[static_cast<std::size_t>(level)].dims;
    const std::int64_t edge[3] = {d.x, d.y, d.z};
    for (int a = 0; a < 3; ++a)
        if (box.lo[a] < 0 || box.hi[a] < box.lo[a] || box.hi[a] > edge[a])
            throw std::out_of_range(source_name + ": box " + describe(box) +
                                    " does not lie inside level " + std::to_string(level) + " (" +
                                    to_string(d) + ")");
}

void check_read(const SourceLayout& layout, int level, const VoxelBox& box, std::size_t out_bytes,
                const std::string& source_name) {
    check_box(layout, level, box, source_name);
    if (out_bytes != static_cast<std::size_t>(box.count()) * voxel_bytes(layout))
        throw std::invalid_argument(source_name + ": " + std::to_string(out_bytes) +
                                    " bytes for the " + std::to_string(box.count()) +
                                    " voxels of box " + describe(box));
}

}  // namespace volpaint
