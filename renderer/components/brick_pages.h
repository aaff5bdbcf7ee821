#pragma once
// The shader component of the bricked path (renderer/bricked_volume.h): the page table, a float
// 3-D texture with one texel per level-0 brick (the affine map from level-0 voxels to atlas
// texels in its slot, which holds the brick at its level: offset in xyz, scale 2^-level in w,
// 0 where the brick is empty), and the mapping from a volume texture coordinate to the atlas
// (atlas_point, into the
// //VP::Atlas slot). Every tap and baked texture of a bricked scene is an atlas with the same
// slots, so one page lookup per sample serves them all.
#include <array>
#include <string>

#include "common/volume/brick_grid.h"
#include "renderer/components/uniform.h"
#include "renderer/shader_generator.h"

namespace volpaint {

class BrickPages {
  public:
    static constexpr int kUnit = 13;  // after the transfer function

    // Uniforms and atlas_point when the layout is bricked, else nothing.
    std::string declarations(const ShaderLayout& layout) const;
    void locate(const UniformLookup& at);
    // Per scene: the volume's level-0 grid and the atlas's size in slots.
    void set(const GlFunctions& gl, const BrickGrid& grid, const std::array<int, 3>& slots) const;

  private:
    Uniform pages_{"sampler3D", "uPages", "per brick: atlas texel = voxel * w + xyz (w 0: empty)"};
    Uniform volume_voxels_{"vec3", "uVolumeVoxels", "level-0 voxels per axis"};
    Uniform page_count_{"ivec3", "uPageCount", "level-0 bricks per axis"};
    Uniform atlas_texel_{"vec3", "uAtlasTexel", "one atlas texel in texture coordinates"};
};

}  // namespace volpaint
