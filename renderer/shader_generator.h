#pragma once
// The per-scene parts of the shaders, composed into the static GLSL of renderer/shaders/ at its
// //VP:: slots: the declarations of the shader components (components/shader_components.h),
// exactly the features the spec enables, the live network with its exact hidden
// count as vec4 multiply-adds, one fetch per packed tap texture, for the ray caster (or, for
// tests, a probability slice through the same network code).
#include <string>

#include "common/features/feature_spec.h"
#include "renderer/render_scene.h"
#include "renderer/tap_layout.h"

namespace volpaint {

// Everything that changes the generated source; a scene with the same layout reuses its program.
struct ShaderLayout {
    FeatureSpec spec;
    int live_hidden = 0;  // 0: no live material
    int baked_count = 0;
    bool transfer_function = false;
    bool shading = true;
    bool bricked = false;  // textures are brick atlases read through the page table

    static ShaderLayout of(const RenderScene& scene);
    TapNeeds tap_needs() const;  // scalar scenes only; RGB fetches one texel per offset
    // Only what the layout reads: a disabled feature leaves no trace in the source.
    bool reads_position() const;  // any position input (its square, its encodings): pn
    bool reads_gradient_magnitude() const;
    bool lit() const { return shading && (live_hidden > 0 || transfer_function); }
    bool operator==(const ShaderLayout&) const = default;
};

enum class ShaderMode {
    RayCast,           // the renderer's single pass
    ProbabilitySlice,  // live probability at voxel centres of slice uSlice, into a float target
};

std::string generate_vertex_shader();
std::string generate_fragment_shader(const ShaderLayout& layout, ShaderMode mode);

// Uniform-array sizes of the live network: four hidden units per vec4.
int hidden_groups(int hidden);

// The most hidden units (a multiple of 4) a live network of `inputs` inputs may have in a
// fragment shader with `uniform_vectors` (GL_MAX_FRAGMENT_UNIFORM_VECTORS): its uW1, uB1, uW2
// and uB2 beside the ray march's own uniforms, the occupancy mask counted at one vector per
// word (the worst packing a driver may choose). A bigger network does not link: bake it.
int max_live_hidden(int uniform_vectors, int inputs);

}  // namespace volpaint
