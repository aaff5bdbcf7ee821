#include "renderer/components/volume_inputs.h"

#include <utility>

#include <glm/vec3.hpp>

namespace volpaint {

namespace {
// Texture coordinate -> i / (n - 1), the position input's normalisation (features.h).
glm::vec3 position_scale(const Dims& d) {
    const auto s = [](std::int64_t n) { return n > 1 ? float(n) / float(n - 1) : 0.0f; };
    return {s(d.x), s(d.y), s(d.z)};
}

glm::vec3 position_offset(const Dims& d) {
    const auto o = [](std::int64_t n) { return n > 1 ? -0.5f / float(n - 1) : 0.0f; };
    return {o(d.x), o(d.y), o(d.z)};
}

template <std::size_t... I>
std::array<Uniform, sizeof...(I)> tap_samplers(std::index_sequence<I...>) {
    return {Uniform("sampler3D", indexed("uTaps", int(I)))...};
}
}  // namespace

VolumeInputs::VolumeInputs() : taps_(tap_samplers(std::make_index_sequence<kMaxTapTextures>())) {}

std::string VolumeInputs::declarations(const ShaderLayout& l) const {
    const bool live = l.live_hidden > 0;
    std::string s = voxel_.declaration();
    if ((live && l.reads_gradient_magnitude()) || l.lit()) s += half_inv_spacing_.declaration();
    if (live && l.reads_position()) s += pos_scale_.declaration() + pos_offset_.declaration();
    const int textures = l.spec.channels == 1 ? l.tap_needs().texture_count() : 0;
    for (int t = 0; t < textures; ++t) s += taps_[std::size_t(t)].declaration();
    const bool colour = l.spec.channels == 3 && live;
    if (colour) s += colour_.declaration();
    if (textures > 0 || colour) s += tap_lo_.declaration() + tap_range_.declaration();
    return s;
}

void VolumeInputs::locate(const UniformLookup& at) {
    for (Uniform* u :
         {&voxel_, &half_inv_spacing_, &pos_scale_, &pos_offset_, &colour_, &tap_lo_, &tap_range_})
        u->locate(at);
    for (Uniform& t : taps_) t.locate(at);
}

void VolumeInputs::set(const GlFunctions& gl, const Dims& d, const Spacing& s,
                       const ValueRange& range) const {
    gl.Uniform3f(voxel_.location(), 1.0f / float(d.x), 1.0f / float(d.y), 1.0f / float(d.z));
    gl.Uniform3f(half_inv_spacing_.location(), 0.5f / s.x, 0.5f / s.y, 0.5f / s.z);
    const glm::vec3 ps = position_scale(d), po = position_offset(d);
    gl.Uniform3f(pos_scale_.location(), ps.x, ps.y, ps.z);
    gl.Uniform3f(pos_offset_.location(), po.x, po.y, po.z);
    gl.Uniform4f(tap_lo_.location(), range.lo, range.lo, range.lo, range.lo);
    const float w = range.width();
    gl.Uniform4f(tap_range_.location(), w, w, w, w);
    for (int t = 0; t < kMaxTapTextures; ++t) gl.Uniform1i(taps_[std::size_t(t)].location(), t);
    gl.Uniform1i(colour_.location(), 0);  // the colour volume takes tap texture 0's unit
}

}  // namespace volpaint
