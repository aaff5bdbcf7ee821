#pragma once
// The shader component of the ray march (shaders/raycast.frag.glsl): the camera, the box and its
// cuts, the step, the jitter, the occupied-brick mask and, when the scene is shaded, the light.
#include <string>

#include <glm/vec3.hpp>

#include "common/volume/volume.h"
#include "renderer/components/uniform.h"
#include "renderer/occupancy.h"
#include "renderer/orbit_camera.h"
#include "renderer/shader_generator.h"

namespace volpaint {

struct RenderSettings;

// What a frame's march depends on besides the camera and the settings.
struct MarchGeometry {
    glm::vec3 extent{1.0f};                            // world size of the whole volume
    glm::vec3 occupied_min{0.0f}, occupied_max{0.0f};  // world box of the occupied bricks
    Dims dims;
    Spacing spacing;
    float value_width = 1;  // the value range's width: what a gradient is measured against
};

class March {
  public:
    // For the //VP::March slot. The occupancy mask's size comes from the C++ constant, so that
    // the shader and the CPU side cannot disagree.
    std::string declarations() const;
    // The light's, ahead of the lighting function (//VP::Lighting) when the scene is shaded.
    std::string lighting_declarations(const ShaderLayout& layout) const;
    void locate(const UniformLookup& at);
    // Per frame; `step_ratio` is the step in voxels.
    void set_frame(const GlFunctions& gl, const OrbitCamera& camera, const RenderSettings& settings,
                   int width, int height, const MarchGeometry& geometry, float step_ratio) const;
    // Per weight version: which bricks may show anything.
    void set_occupancy(const GlFunctions& gl, const OccupancyMask& mask, const OccupancyGrid& grid,
                       const Dims& dims) const;

  private:
    Uniform inv_view_proj_{"mat4", "uInvViewProj"};
    Uniform viewport_{"vec2", "uViewport"};
    Uniform box_min_{"vec3", "uBoxMin", "world box of the volume (or of its non-empty part)"};
    Uniform box_max_{"vec3", "uBoxMax"};
    Uniform tex_scale_{"vec3", "uTexScale", "world -> texture: p = x * uTexScale + uTexOffset"};
    Uniform tex_offset_{"vec3", "uTexOffset"};
    Uniform step_{"float", "uStep", "world step, at most one voxel along every axis"};
    Uniform jitter_{"float", "uJitter", "1: per-pixel jittered start, 0: none"};
    Uniform max_steps_{"int", "uMaxSteps"};
    Uniform cut0_{"vec4", "uCut0", "cut away where dot(n, x) > d for both planes (n, d)"};
    Uniform cut1_{"vec4", "uCut1"};
    Uniform background_{"vec3", "uBackground"};
    Uniform occupancy_{"uint", "uOccupancy", "one bit per brick: may anything show there?"};
    Uniform brick_count_{"ivec3", "uBrickCount"};
    Uniform brick_scale_{"vec3", "uBrickScale", "texture coordinate -> brick coordinate"};
    Uniform skip_empty_{"bool", "uSkipEmpty"};
    // Shading (shaders/lighting.glsl).
    Uniform light_{"vec3", "uLight", "ambient, diffuse, specular"};
    Uniform gradient_ramp_{"vec2", "uGradientRamp", "no shading below x, full above y"};
};

}  // namespace volpaint
