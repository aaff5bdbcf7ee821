#pragma once
// A pyramid of uint16 voxels computed from their coordinates, for the brick tests and the
// protocol bench: any level of any size without holding it, the same bytes on every read, smooth
// with a little noise (as a scan is), so DEFLATE has something to do but not everything.
#include <cstdint>
#include <cstring>
#include <string>

#include "common/base/volume_error.h"
#include "common/volume/voxel_source.h"

namespace volpaint::testing {

class PyramidTestSource final : public VoxelSource {
  public:
    PyramidTestSource(Dims level0, int levels) {
        layout_.type = DataType::UInt16;
        layout_.channels = 1;
        layout_.spacing = {0.5f, 0.5f, 0.8f};
        layout_.map = {0.25f, -100.0f};  // travels in SOURCE: a renderer applies it
        for (int k = 0; k < levels; ++k) {
            const std::int64_t f = std::int64_t(1) << k;
            const Dims d{(level0.x + f - 1) / f, (level0.y + f - 1) / f, (level0.z + f - 1) / f};
            layout_.levels.push_back({d, {int(f), int(f), int(f)}, {64, 64, 64}});
        }
    }
    static std::uint16_t voxel(int level, std::int64_t x, std::int64_t y, std::int64_t z) {
        const std::uint64_t h = std::uint64_t(x * 73856093 ^ y * 19349663 ^ z * 83492791);
        return std::uint16_t(1000 * level + 3 * x + 5 * y + 7 * z + (h >> 7) % 16);
    }
    const SourceLayout& layout() const override { return layout_; }
    void read(int level, const VoxelBox& box, std::span<std::byte> out) const override {
        if (out.size() != std::size_t(box.count()) * 2)
            throw VolumeError(name(), "buffer of another size than the box");
        auto* to = out.data();
        for (std::int64_t z = box.lo[2]; z < box.hi[2]; ++z)
            for (std::int64_t y = box.lo[1]; y < box.hi[1]; ++y)
                for (std::int64_t x = box.lo[0]; x < box.hi[0]; ++x, to += 2) {
                    const std::uint16_t v = voxel(level, x, y, z);
                    std::memcpy(to, &v, 2);
                }
    }
    std::string name() const override { return "pyramid test source"; }

  private:
    SourceLayout layout_;
};

}  // namespace volpaint::testing
