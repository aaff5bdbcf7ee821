#pragma once
// The shader component of the 1-D transfer function: an RGBA lookup over the volume's value
// range, at texture unit kUnit, with the range and the material's opacity.
#include <string>

#include "renderer/components/uniform.h"
#include "renderer/shader_generator.h"
#include "renderer/volume_textures.h"

namespace volpaint {

class TransferFunction {
  public:
    static constexpr int kUnit = 12;  // after the baked materials

    std::string declarations(const ShaderLayout& layout) const;
    void locate(const UniformLookup& at);
    void set_sampler(const GlFunctions& gl) const;
    // `opacity` already corrected for the step.
    void set_style(const GlFunctions& gl, const ValueRange& range, float opacity) const;

  private:
    Uniform texture_{"sampler2D", "uTransfer"};
    Uniform range_{"vec4", "uTransferRange", "lo, 1 / (hi - lo), opacity"};
};

}  // namespace volpaint
