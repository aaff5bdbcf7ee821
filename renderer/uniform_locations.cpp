#include "renderer/uniform_locations.h"

#include "renderer/shader_uniforms.h"

namespace volpaint {

namespace {
void locate_inputs(const VolumeUniforms::Lookup& at, VolumeUniforms& u) {
    using namespace uniform;
    u.voxel = at(kVoxel);
    u.half_inv_spacing = at(kHalfInvSpacing);
    u.pos_scale = at(kPosScale);
    u.pos_offset = at(kPosOffset);
    u.tap_lo = at(kTapLo);
    u.tap_range = at(kTapRange);
    u.colour = at(kColour);
    for (int t = 0; t < kMaxTapTextures; ++t) u.taps[t] = at(indexed(kTaps, t));
}

void locate_materials(const VolumeUniforms::Lookup& at, VolumeUniforms& u) {
    using namespace uniform;
    u.live_colour = at(kLiveColour);
    u.live_ramp = at(kLiveRamp);
    u.transfer = at(kTransfer);
    u.transfer_range = at(kTransferRange);
    for (int b = 0; b < kMaxBaked; ++b) {
        u.baked[b] = at(indexed(kBaked, b));
        u.baked_colour[b] = at(indexed(kBakedColour, b));
        u.baked_ramp[b] = at(indexed(kBakedRamp, b));
    }
}

void locate_network(const VolumeUniforms::Lookup& at, VolumeUniforms& u) {
    using namespace uniform;
    u.w1 = at(kW1);
    u.b1 = at(kB1);
    u.w2 = at(kW2);
    u.b2 = at(kB2);
    u.pos_lo = at(kPosLo);
    u.pos_hi = at(kPosHi);
}

void locate_march(const VolumeUniforms::Lookup& at, VolumeUniforms& u) {
    using namespace uniform;
    u.inv_view_proj = at(kInvViewProj);
    u.viewport = at(kViewport);
    u.box_min = at(kBoxMin);
    u.box_max = at(kBoxMax);
    u.tex_scale = at(kTexScale);
    u.tex_offset = at(kTexOffset);
    u.step = at(kStep);
    u.jitter = at(kJitter);
    u.max_steps = at(kMaxSteps);
    u.cut0 = at(kCut0);
    u.cut1 = at(kCut1);
    u.background = at(kBackground);
    u.light = at(kLight);
    u.gradient_ramp = at(kGradientRamp);
    u.occupancy = at(kOccupancy);
    u.brick_count = at(kBrickCount);
    u.brick_scale = at(kBrickScale);
    u.skip_empty = at(kSkipEmpty);
    u.slice = at(kSlice);
}
}  // namespace

VolumeUniforms VolumeUniforms::locate(const Lookup& location) {
    VolumeUniforms u;
    locate_inputs(location, u);
    locate_materials(location, u);
    locate_network(location, u);
    locate_march(location, u);
    return u;
}

VolumeProgram link_volume_program(const GlFunctions& gl, const std::string& vertex,
                                  const std::string& fragment) {
    VolumeProgram p{make_program(gl, vertex, fragment), {}};
    const GLuint id = p.program.id();
    p.uniforms = VolumeUniforms::locate(
        [&](const std::string& name) { return gl.GetUniformLocation(id, name.c_str()); });
    return p;
}

}  // namespace volpaint
