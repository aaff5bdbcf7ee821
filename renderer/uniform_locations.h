#pragma once
// The uniform locations of a linked ray-cast or slice program, looked up once after linking
// instead of by name in every frame. -1 marks a uniform the program lacks (its layout leaves it
// out, or the compiler dropped it as unused); glUniform* ignores location -1.
#include <array>
#include <cstddef>
#include <functional>
#include <string>

#include "renderer/gl_handle.h"
#include "renderer/tap_layout.h"

namespace volpaint {

inline constexpr int kMaxTapTextures = (kTapCount + kTapsPerTexture - 1) / kTapsPerTexture;
inline constexpr int kMaxBaked = 8;  // frozen materials per scene, each one texture unit

template <std::size_t N>
constexpr std::array<GLint, N> no_locations() {
    std::array<GLint, N> a{};
    a.fill(-1);
    return a;
}

struct VolumeUniforms {
    // The volume and the network's inputs (set once per scene).
    GLint voxel = -1, half_inv_spacing = -1, pos_scale = -1, pos_offset = -1;
    GLint tap_lo = -1, tap_range = -1, colour = -1;
    std::array<GLint, kMaxTapTextures> taps = no_locations<kMaxTapTextures>();
    // Materials.
    GLint live_colour = -1, live_ramp = -1, transfer = -1, transfer_range = -1;
    std::array<GLint, kMaxBaked> baked = no_locations<kMaxBaked>();
    std::array<GLint, kMaxBaked> baked_colour = no_locations<kMaxBaked>();
    std::array<GLint, kMaxBaked> baked_ramp = no_locations<kMaxBaked>();
    // The live network (set per weight version).
    GLint w1 = -1, b1 = -1, w2 = -1, b2 = -1, pos_lo = -1, pos_hi = -1;
    // The ray march (set per frame) and empty-space skipping (per weight version).
    GLint inv_view_proj = -1, viewport = -1, box_min = -1, box_max = -1;
    GLint tex_scale = -1, tex_offset = -1, step = -1, jitter = -1, max_steps = -1;
    GLint cut0 = -1, cut1 = -1, background = -1, light = -1, gradient_ramp = -1;
    GLint occupancy = -1, brick_count = -1, brick_scale = -1, skip_empty = -1;
    // The probability slice.
    GLint slice = -1;

    // `location` maps a name to its location (a test passes one that records the names).
    using Lookup = std::function<GLint(const std::string& name)>;
    static VolumeUniforms locate(const Lookup& location);
};

// A linked program with its locations.
struct VolumeProgram {
    GlProgram program;
    VolumeUniforms uniforms;
};

// Compiles, links (throwing as make_program does) and looks up every location.
VolumeProgram link_volume_program(const GlFunctions& gl, const std::string& vertex,
                                  const std::string& fragment);

}  // namespace volpaint
