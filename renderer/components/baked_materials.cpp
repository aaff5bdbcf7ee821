#include "renderer/components/baked_materials.h"

namespace volpaint {

BakedMaterials::BakedMaterials() {
    for (int b = 0; b < kMaxBaked; ++b)
        baked_.push_back(
            {Uniform("sampler3D", indexed("uBaked", b), "rgb: normal * 0.5 + 0.5, a: probability"),
             Uniform("vec4", indexed("uBakedColour", b)),
             Uniform("vec2", indexed("uBakedRamp", b))});
}

std::string BakedMaterials::declarations(const ShaderLayout& l) const {
    std::string s;
    for (int b = 0; b < l.baked_count; ++b) {
        const Baked& m = baked_[std::size_t(b)];
        s += m.texture.declaration() + m.colour.declaration() + m.ramp.declaration();
    }
    return s;
}

void BakedMaterials::locate(const UniformLookup& at) {
    for (Baked& m : baked_)
        for (Uniform* u : {&m.texture, &m.colour, &m.ramp}) u->locate(at);
}

void BakedMaterials::set_samplers(const GlFunctions& gl, int count) const {
    for (int b = 0; b < count; ++b)
        gl.Uniform1i(baked_[std::size_t(b)].texture.location(), kFirstUnit + b);
}

void BakedMaterials::set_style(const GlFunctions& gl, int b, const MaterialStyle& style,
                               float opacity) const {
    const Baked& m = baked_.at(std::size_t(b));
    gl.Uniform2f(m.ramp.location(), style.ramp.lo, 1.0f / (style.ramp.hi - style.ramp.lo));
    gl.Uniform4f(m.colour.location(), style.colour[0], style.colour[1], style.colour[2], opacity);
}

}  // namespace volpaint
