#include "renderer/components/transfer_function.h"

namespace volpaint {

std::string TransferFunction::declarations(const ShaderLayout& l) const {
    return l.transfer_function ? texture_.declaration() + range_.declaration() : std::string();
}

void TransferFunction::locate(const UniformLookup& at) {
    texture_.locate(at);
    range_.locate(at);
}

void TransferFunction::set_sampler(const GlFunctions& gl) const {
    gl.Uniform1i(texture_.location(), kUnit);
}

void TransferFunction::set_style(const GlFunctions& gl, const ValueRange& range,
                                 float opacity) const {
    gl.Uniform4f(range_.location(), range.lo, 1.0f / range.width(), opacity, 0);
}

}  // namespace volpaint
