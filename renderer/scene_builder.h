#pragma once
// RenderScenes from a scene description: the trainer's SCENE and newest weights, or what a run was
// given (weight sets and their looks, or nothing: a plain 1-D transfer function).
#include <array>
#include <memory>
#include <span>
#include <vector>

#include "common/learning/weight_set.h"
#include "common/paint/material.h"
#include "protocol/scene.h"
#include "renderer/render_scene.h"

namespace volpaint {

// The one place a scene's materials become render materials. The last material that is not
// frozen is live (its network runs in the shader); every other one is baked on the CPU from its
// entry in `weights` (found by material id), or left out while it has none that fit the spec.
// A live network over max_live_hidden units (0: no limit), by the scene or by its weights, would
// not link: that material is baked too.
RenderScene build_render_scene(const protocol::Scene& scene, std::shared_ptr<const Volume> volume,
                               std::span<const WeightSet> weights, int max_live_hidden = 0);

enum class LiveChoice { LastLive, AllFrozen };

// The scene a set of weights describes: one material per set (ids must differ), the last one live
// or every one frozen. `styles`, when given (one per weight set), name and colour the materials as
// the trainer did. Throws std::invalid_argument when a set does not fit the spec.
protocol::Scene weight_scene(const FeatureSpec& spec, const std::vector<WeightSet>& weight_sets,
                             LiveChoice choice, const std::vector<MaterialStyle>& styles = {});

// build_render_scene of weight_scene, validated.
RenderScene make_weight_scene(std::shared_ptr<const Volume> volume, const FeatureSpec& spec,
                              const std::vector<WeightSet>& weight_sets, LiveChoice choice,
                              const std::vector<MaterialStyle>& styles = {});

// A ramp over the upper part of the value range, for a scene without networks.
RenderScene make_transfer_function_scene(std::shared_ptr<const Volume> volume);

// Colour of the i-th material (a fixed palette).
std::array<float, 3> material_colour(std::size_t i);

}  // namespace volpaint
