#pragma once
// What the renderer draws: one volume, its feature spec and a list of materials. At most one
// material is live (its newest network runs per sample in the shader); frozen materials are baked
// into a texture, from a probability per voxel or from their network (then the renderer
// classifies slab by slab and never holds the probabilities whole); a 1-D transfer-function
// material maps value to colour directly.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "common/features/feature_spec.h"
#include "common/learning/weight_set.h"
#include "common/paint/material.h"
#include "common/volume/volume.h"
#include "common/volume/voxel_source.h"

namespace volpaint {

enum class MaterialKind { Live, Baked, TransferFunction };

struct Material {
    std::uint32_t id = 0;  // the WeightSet::material_id a live material listens to
    MaterialStyle style;   // its opacity is that of probability 1 over one voxel of travel
    MaterialKind kind = MaterialKind::Live;
    int hidden = 0;  // Live: the network's hidden-unit count (its shape is part of the scene)
    // Baked: one value per voxel, or the network to classify the volume with; with neither,
    // nothing yet (the live material on the bake path before its first weights).
    std::shared_ptr<const std::vector<float>> probability;
    std::shared_ptr<const WeightSet> weights;
    std::vector<glm::vec4> transfer_function;  // TransferFunction: RGBA over the value range
};

struct RenderScene {
    std::shared_ptr<const Volume> volume;
    // Where the bricked path reads its bricks (and coarse levels, where the source has them);
    // null: the volume itself (common/volume/in_memory_source.h). Same grid as the volume.
    std::shared_ptr<const VoxelSource> source;
    // Which level of `source` the volume is: 0, the same grid; k > 0, the source's level k held
    // whole (a volume too big to hold, its finer levels streamed: renderer/streamed_source.h),
    // and then the grid drawn is the source's level 0 and the scene is always bricked.
    int volume_level = 0;
    FeatureSpec spec;
    std::vector<Material> materials;
    bool shading = true;

    // Throws std::invalid_argument naming the material or field that cannot be rendered.
    void validate() const;
    const Material* live_material() const;
    // The grid drawn: the source's level 0 where the volume is a coarser level, else the volume's.
    Dims grid_dims() const;
    Spacing grid_spacing() const;
};

}  // namespace volpaint
