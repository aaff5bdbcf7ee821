#include "common/volume/memory_pyramid.h"

#include "common/volume/pyramid.h"
#include "common/volume/read_checks.h"

namespace volpaint {

MemoryPyramid::MemoryPyramid(std::shared_ptr<const Volume> volume) {
    levels_.emplace_back(volume);
    layout_ = levels_.front().layout();
    const std::vector<Dims> dims = pyramid_dims(volume->dims());
    for (std::size_t k = 1; k < dims.size(); ++k) {
        const Volume& finer = levels_.back().volume();
        const int f = 1 << k;
        const Spacing s{layout_.spacing.x * float(f), layout_.spacing.y * float(f),
                        layout_.spacing.z * float(f)};
        auto coarse =
            std::make_shared<Volume>(dims[k], layout_.channels, s, layout_.type, layout_.map);
        downsample(finer.stored(), {{0, 0, 0}, {dims[k].x, dims[k].y, dims[k].z}}, finer.dims(),
                   layout_.type, layout_.channels, coarse->stored());
        coarse->orientation = volume->orientation;
        coarse->source = volume->source;
        levels_.emplace_back(std::move(coarse));
        layout_.levels.push_back(
            SourceLevel{.dims = dims[k], .factor = {f, f, f}, .chunk = {64, 64, 64}});
    }
}

void MemoryPyramid::read(int level, const VoxelBox& box, std::span<std::byte> out) const {
    check_read(layout_, level, box, out.size(), name());
    levels_[static_cast<std::size_t>(level)].read(0, box, out);
}

}  // namespace volpaint
