#pragma once
// The shader component of the live material: the network's weights (uploaded per weight
// version), the position box they were trained in, and the material's colour and opacity ramp.
// Its declarations carry the sigmoids the network body calls.
#include <string>

#include "common/learning/weight_set.h"
#include "common/paint/material.h"
#include "renderer/components/uniform.h"
#include "renderer/shader_generator.h"

namespace volpaint {

class LiveMaterial {
  public:
    // The ray caster's declarations; the probability slice has no colour (ShaderMode).
    std::string declarations(const ShaderLayout& layout, ShaderMode mode) const;
    void locate(const UniformLookup& at);
    // Layer-1 weights regrouped so that each input multiplies four hidden units at once, and
    // every weight scaled by log2(e) so that the shader's sigmoid is 1 / (1 + 2^-a).
    void set_network(const GlFunctions& gl, const WeightSet& weights) const;
    // `opacity` already corrected for the step; 0 until the first weights arrive.
    void set_style(const GlFunctions& gl, const MaterialStyle& style, float opacity) const;

  private:
    Uniform w1_{"vec4", "uW1"};
    Uniform b1_{"vec4", "uB1"};
    Uniform w2_{"vec4", "uW2"};
    Uniform b2_{"float", "uB2"};
    Uniform pos_lo_{"vec3", "uPosLo", "the weights' position box"};
    Uniform pos_hi_{"vec3", "uPosHi"};
    Uniform colour_{"vec4", "uLiveColour", "rgb, opacity"};
    Uniform ramp_{"vec2", "uLiveRamp", "probability -> opacity: lo, 1 / (hi - lo)"};
};

}  // namespace volpaint
