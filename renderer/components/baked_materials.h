#pragma once
// The shader component of the frozen materials baked into textures (one RGBA texture each:
// normal in rgb, probability in a), with each one's colour and opacity ramp. Baked material b
// samples texture unit kFirstUnit + b.
#include <string>
#include <vector>

#include "common/paint/material.h"
#include "common/paint/paint_limits.h"
#include "renderer/components/uniform.h"
#include "renderer/shader_generator.h"

namespace volpaint {

// Frozen materials per scene, each one texture unit: all of kMaxMaterials but the live one.
inline constexpr int kMaxBaked = int(kMaxMaterials) - 1;

class BakedMaterials {
  public:
    static constexpr int kFirstUnit = 4;  // after the tap textures (VolumeInputs)

    BakedMaterials();
    std::string declarations(const ShaderLayout& layout) const;
    void locate(const UniformLookup& at);
    void set_samplers(const GlFunctions& gl, int count) const;
    // `opacity` already corrected for the step.
    void set_style(const GlFunctions& gl, int b, const MaterialStyle& style, float opacity) const;

  private:
    struct Baked {
        Uniform texture, colour, ramp;
    };
    std::vector<Baked> baked_;  // kMaxBaked of them
};

}  // namespace volpaint
