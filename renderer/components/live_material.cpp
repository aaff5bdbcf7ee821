#include "renderer/components/live_material.h"

#include <sstream>
#include <vector>

namespace volpaint {

namespace {
std::string sigmoid_functions(int hidden) {
    std::ostringstream s;
    // Pre-activations arrive in base-2 units (log2(e) is folded into the weights on upload), so
    // exp2 serves without a multiply. The exponent is clamped: 2^126 is finite in float, and
    // beyond it the result is 0 or 1 anyway.
    s << "float sig(float a) { return 1.0 / (1.0 + exp2(-clamp(a, -126.0, 126.0))); }\n";
    const int remainder = hidden % 4;
    for (int n = 2; n <= 4; ++n)
        if ((n == 4 && hidden >= 4) || n == remainder)
            s << "vec" << n << " sig(vec" << n << " a) { return vec" << n << "(1.0) / (vec" << n
              << "(1.0) + exp2(-clamp(a, -126.0, 126.0))); }\n";
    return s.str();
}
}  // namespace

std::string LiveMaterial::declarations(const ShaderLayout& l, ShaderMode mode) const {
    if (l.live_hidden <= 0) return "";
    std::ostringstream s;
    if (mode == ShaderMode::RayCast) s << colour_.declaration() << ramp_.declaration();
    // Clamped into the weights' position box (common/features/position_box.h).
    if (l.reads_position()) s << pos_lo_.declaration() << pos_hi_.declaration();
    const int inputs = l.spec.input_count();
    const int groups = hidden_groups(l.live_hidden);
    s << "// Live network: " << inputs << " inputs, " << l.live_hidden
      << " hidden units, 1 output.\n"
      << "// uW1[input * " << groups << " + group]: hidden unit 4 * group + i in component i\n"
      << w1_.declaration(std::to_string(inputs * groups)) << b1_.declaration(std::to_string(groups))
      << w2_.declaration(std::to_string(groups)) << b2_.declaration()
      << sigmoid_functions(l.live_hidden);
    return s.str();
}

void LiveMaterial::locate(const UniformLookup& at) {
    for (Uniform* u : {&w1_, &b1_, &w2_, &b2_, &pos_lo_, &pos_hi_, &colour_, &ramp_}) u->locate(at);
}

void LiveMaterial::set_network(const GlFunctions& gl, const WeightSet& w) const {
    constexpr float kLog2e = 1.44269504f;
    const int groups = hidden_groups(w.hidden);
    std::vector<float> w1(std::size_t(w.inputs) * groups * 4, 0.0f), b1(groups * 4, 0.0f),
        w2(groups * 4, 0.0f);
    for (int h = 0; h < w.hidden; ++h) {
        for (int i = 0; i < w.inputs; ++i)
            w1[(std::size_t(i) * groups + h / 4) * 4 + h % 4] =
                kLog2e * w.w1[std::size_t(h) * w.inputs + i];
        b1[h] = kLog2e * w.b1[h];
        w2[h] = kLog2e * w.w2[h];
    }
    gl.Uniform4fv(w1_.location(), GLsizei(w.inputs * groups), w1.data());
    gl.Uniform4fv(b1_.location(), groups, b1.data());
    gl.Uniform4fv(w2_.location(), groups, w2.data());
    gl.Uniform1f(b2_.location(), kLog2e * w.b2);
    gl.Uniform3f(pos_lo_.location(), w.box.lo[0], w.box.lo[1], w.box.lo[2]);
    gl.Uniform3f(pos_hi_.location(), w.box.hi[0], w.box.hi[1], w.box.hi[2]);
}

void LiveMaterial::set_style(const GlFunctions& gl, const MaterialStyle& style,
                             float opacity) const {
    gl.Uniform4f(colour_.location(), style.colour[0], style.colour[1], style.colour[2], opacity);
    gl.Uniform2f(ramp_.location(), style.ramp.lo, 1.0f / (style.ramp.hi - style.ramp.lo));
}

}  // namespace volpaint
