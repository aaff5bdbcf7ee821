#pragma once
// What a renderer must know besides the weights: which volume, which inputs, which materials.
// Travels as JSON in SCENE frames; changes rarely (new volume, material added, spec changed).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "common/features/feature_spec.h"
#include "common/paint/material.h"
#include "common/volume/volume.h"

namespace volpaint::protocol {

struct VolumeIdentity {
    Dims dims;
    Spacing spacing;
    int channels = 1;
    std::string datatype = "float32";  // on disk, as common/volume/volume.h names it
    std::uint64_t hash = 0;            // common/volume/volume_hash.h; JSON "xxh64:<16 hex>"

    std::size_t voxel_bytes() const {  // float32 voxels as they travel in VOLUME_CHUNK
        return std::size_t(dims.count()) * std::size_t(channels) * sizeof(float);
    }
    bool operator==(const VolumeIdentity&) const = default;
};

// Computes the hash: O(voxels), tens of milliseconds for 256^3.
VolumeIdentity identify_volume(const Volume& volume);

struct MaterialInfo {
    std::uint32_t id = 0;
    MaterialStyle style;  // JSON: its keys sit beside the others, {"id", "name", "colour", ...}
    bool frozen = false;  // frozen: baked into a classified texture; live: evaluated in the shader
    int hidden = 8;       // hidden units of its m-n-1 network (m comes from the spec)
    bool operator==(const MaterialInfo&) const = default;
};

struct Scene {
    std::uint64_t version = 0;  // the trainer's own count; bumped on every change
    VolumeIdentity volume;
    FeatureSpec spec;
    std::vector<MaterialInfo> materials;
    bool operator==(const Scene&) const = default;
};

// What differs between two scenes, so a renderer rebuilds only what it must.
struct SceneChange {
    bool volume = false;     // another volume: reload or fetch it
    bool spec = false;       // other inputs: regenerate the shader
    bool materials = false;  // added, removed, renamed, recoloured, frozen...
    bool any() const { return volume || spec || materials; }
};
SceneChange compare_scenes(const Scene& before, const Scene& after);

// What one renderer can take, checked when a SCENE arrives and before any work is done for it
// (baking, allocating), so a scene it cannot show costs nothing. 0 = no limit.
struct SceneLimits {
    int max_baked = 0;                   // materials baked on the CPU: every one but the live one
    std::uint64_t max_volume_bytes = 0;  // float32 voxels of a volume fetched over the wire
};
// Materials a renderer bakes for this scene: all but the last non-frozen one (which is live).
int baked_material_count(const Scene& scene);
// Why the scene's materials exceed the limits, or "" when they fit (the volume is checked when
// a fetch starts: a local copy with the scene's hash needs no new memory).
std::string scene_limit_violation(const Scene& scene, const SceneLimits& limits);

void to_json(nlohmann::json& j, const VolumeIdentity& v);
void from_json(const nlohmann::json& j, VolumeIdentity& v);
void to_json(nlohmann::json& j, const MaterialInfo& m);
void from_json(const nlohmann::json& j, MaterialInfo& m);
void to_json(nlohmann::json& j, const Scene& s);
void from_json(const nlohmann::json& j, Scene& s);  // throws nlohmann or std::invalid_argument

}  // namespace volpaint::protocol
