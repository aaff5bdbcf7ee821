#pragma once
// The shader component of the volume and the network's inputs: the tap textures (scalar) or
// the colour volume (RGB), how their texels map to raw values, the voxel size and the position
// mapping. It declares only what the layout reads, and its samplers sit at texture units 0-3.
#include <array>
#include <string>

#include "common/volume/volume.h"
#include "renderer/components/uniform.h"
#include "renderer/shader_generator.h"
#include "renderer/tap_layout.h"
#include "renderer/volume_textures.h"

namespace volpaint {

inline constexpr int kMaxTapTextures = (kTapCount + kTapsPerTexture - 1) / kTapsPerTexture;

class VolumeInputs {
  public:
    VolumeInputs();
    std::string declarations(const ShaderLayout& layout) const;
    void locate(const UniformLookup& at);
    // Once per scene: the grid drawn (its voxels and spacing) and the raw value range its
    // textures were packed with.
    void set(const GlFunctions& gl, const Dims& dims, const Spacing& spacing,
             const ValueRange& range) const;

  private:
    Uniform voxel_{"vec3", "uVoxel", "one voxel in texture coordinates"};
    Uniform half_inv_spacing_{"vec3", "uHalfInvSpacing",
                              "1 / (2 * spacing), for central differences"};
    Uniform pos_scale_{"vec3", "uPosScale", "texture coordinate -> i / (n - 1)"};
    Uniform pos_offset_{"vec3", "uPosOffset"};
    std::array<Uniform, kMaxTapTextures> taps_;
    Uniform colour_{"sampler3D", "uColour"};
    Uniform tap_lo_{"vec4", "uTapLo", "raw value = uTapLo + uTapRange * unorm16 texel"};
    Uniform tap_range_{"vec4", "uTapRange"};
};

}  // namespace volpaint
