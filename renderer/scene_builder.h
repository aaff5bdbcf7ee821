#pragma once
// Scenes from what a run was given: the last weight set live and the others frozen (baked on the
// CPU), or everything frozen, or a plain 1-D transfer function when there are no weights.
#include <memory>
#include <vector>

#include "common/material.h"
#include "common/weight_set.h"
#include "renderer/render_scene.h"

namespace volpaint {

enum class LiveChoice { LastLive, AllFrozen };

// `styles`, when given (one per weight set), name and colour the materials as the trainer did.
RenderScene make_weight_scene(std::shared_ptr<const Volume> volume, const FeatureSpec& spec,
                              const std::vector<WeightSet>& weight_sets, LiveChoice choice,
                              const std::vector<MaterialStyle>& styles = {});

// A ramp over the upper part of the value range, for a scene without networks.
RenderScene make_transfer_function_scene(std::shared_ptr<const Volume> volume);

// Colour of the i-th material (a fixed palette).
glm::vec3 material_colour(std::size_t i);

}  // namespace volpaint
