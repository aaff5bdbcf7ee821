#pragma once
// Texel data for the renderer's 3-D textures, built on the CPU once per scene: packed scalar taps
// (RGBA16, see tap_layout.h), colour volumes (RGBA16) and baked materials (RGBA16: probability in
// alpha, its gradient direction in rgb, so one fetch gives both opacity and shading normal).
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "common/volume/volume.h"

namespace volpaint {

struct ValueRange {
    float lo = 0, hi = 1;
    float width() const { return hi > lo ? hi - lo : 1.0f; }
};

// Texture `texture` of the packed scalar taps: four unorm16 values per voxel over `range`.
std::vector<std::uint16_t> pack_scalar_taps(const Volume& volume, int texture, ValueRange range);
// The colour volume as RGBA16 (alpha unused) over `range`.
std::vector<std::uint16_t> pack_colour(const Volume& volume, ValueRange range);
// A baked material: rgb = 0.5 + 0.5 * n, n the probability gradient's direction scaled down to
// zero where the probability is flat; a = probability. Holds its buffers between calls: the live
// material is re-packed at every weight version, and fresh 100 MB allocations (zeroed, then
// page-faulted in) cost this VM more than the packing itself.
class BakedTexels {
  public:
    const std::vector<std::uint16_t>& pack(const Volume& volume,
                                           const std::vector<float>& probability);

  private:
    std::vector<float> smooth_, scratch_;
    std::vector<std::uint16_t> texels_;
};

}  // namespace volpaint
