#pragma once
// The shader components of the ray caster and the probability slice. Each one owns its
// uniforms: it writes their GLSL declarations into its slot (only those its layout reads), looks
// their locations up once after linking, and sets their values. A uniform thus lives in one class,
// its name written once (uniform.h).
#include <string>

#include "renderer/components/baked_materials.h"
#include "renderer/components/brick_pages.h"
#include "renderer/components/live_material.h"
#include "renderer/components/march.h"
#include "renderer/components/transfer_function.h"
#include "renderer/components/uniform.h"
#include "renderer/components/volume_inputs.h"
#include "renderer/gl_handle.h"
#include "renderer/shader_generator.h"

namespace volpaint {

static_assert(BakedMaterials::kFirstUnit >= kMaxTapTextures &&
              BakedMaterials::kFirstUnit + kMaxBaked <= TransferFunction::kUnit &&
              TransferFunction::kUnit < BrickPages::kUnit);

struct ShaderComponents {
    VolumeInputs inputs;
    LiveMaterial live;
    BakedMaterials baked;
    TransferFunction transfer;
    March march;
    BrickPages pages;
    Uniform slice{"float", "uSlice", "the probability slice's z, in voxels"};

    // The ray caster's //VP::Declarations; the march fills its own slots (march.h).
    std::string ray_cast_declarations(const ShaderLayout& layout) const;
    std::string slice_declarations(const ShaderLayout& layout) const;
    void locate(const UniformLookup& at);
};

// A linked program with its components' locations.
struct VolumeProgram {
    GlProgram program;
    ShaderComponents components;
};

// Compiles, links (throwing as make_program does) and looks up every location.
VolumeProgram link_volume_program(const GlFunctions& gl, const std::string& vertex,
                                  const std::string& fragment);

}  // namespace volpaint
