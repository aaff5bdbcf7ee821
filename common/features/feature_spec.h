#pragma once
// What a scene feeds its network: the one source of truth for the CPU extractor, the CPU
// classifier, the shader generator and the SCENE message. A disabled feature costs nothing
// anywhere.
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "common/features/feature_input.h"

namespace volpaint {

// Input order, fixed everywhere (CPU, GLSL, wire):
//   1. value: the voxel's value (scalar) or its R, G, B (colour)          [channels]
//   2. gradient magnitude: central differences scaled by spacing (scalar only) [1]
//   3. neighbours: offsets +x, -x, +y, -y, +z, -z at distance 1, then the same six at
//      distance 2 when there are 12; each gives `channels` values          [neighbours * channels]
//   4. position: x, y, z scaled to [0, 1] (i / (n - 1), 0 for n == 1)      [3]
//   5. position squared: (2x - 1)^2, (2y - 1)^2, (2z - 1)^2 of those x, y, z [3]
//      (lets one hidden unit draw an axis-aligned ellipsoid; no texture fetch in a shader)
//   6. position encodings: for x, then y, then z, for octave f = 0 .. position_frequencies - 1,
//      sin(2^f pi p) and cos(2^f pi p) of that axis's p above               [6 * frequencies]
//      (sharper position boundaries than a small sigmoid net draws from p alone; computed from
//      the sample position in a shader, no texture fetch)
// Borders clamp, as a GL texture with CLAMP_TO_EDGE sampled at voxel centres does.
struct FeatureSpec {
    int channels = 1;  // 1 scalar, 3 RGB
    bool value = true;
    bool gradient = true;  // ignored (and rejected by validate) for RGB
    int neighbours = 6;    // 0, 6 or 12
    bool position = true;
    bool position_squared = false;  // added after the paper's inputs; default off
    int position_frequencies = 0;   // 0 .. kMaxPositionFrequencies octaves of sin/cos encodings

    static constexpr int kMaxPositionFrequencies = 8;  // 2^7 half periods: under 2 voxels at 256

    // The enabled inputs in the order above: the one list every consumer walks.
    std::vector<FeatureInput> inputs() const;
    int input_count() const;
    std::vector<std::string> input_names() const;  // e.g. "value", "grad", "n+x1", "pos_x"
    // Throws std::invalid_argument naming the field when the spec cannot be built.
    void validate() const;

    bool operator==(const FeatureSpec&) const = default;

    // The paper's scalar spec: value, gradient, 6 neighbours, position = 11 inputs.
    static FeatureSpec paper_scalar();
    // The paper's 11 plus position squared (14 inputs): the spec measured best on the Colin27
    // brain strokes (see tests/bench/error_vs_time_bench.cpp).
    static FeatureSpec paper_squared_scalar();
    // The trainer's default: paper_squared_scalar plus position encodings at 3 octaves (32
    // inputs), measured best on the corpus of structures (scripts/bench.sh corpus, docs/corpus.md).
    static FeatureSpec recommended_scalar();
    // The paper's colour spec: RGB, 6 or 12 neighbours, position = 24 or 42 inputs.
    static FeatureSpec paper_rgb(int neighbours);
};

void to_json(nlohmann::json& j, const FeatureSpec& spec);
void from_json(const nlohmann::json& j, FeatureSpec& spec);  // validates; throws with the field

}  // namespace volpaint
