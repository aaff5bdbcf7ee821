#pragma once
// One input of a scene's network. FeatureSpec::inputs() lists them in their fixed order, and
// every consumer walks that list: the CPU extractor and classifier, the shader generator, the
// occupancy bounds, the input names. Adding an input kind means an enum entry here, its place in
// FeatureSpec::inputs(), its CPU expression (common/features/features.h) and its GLSL expression
// (renderer/shader_generator.cpp); -Wswitch names any other switch that must learn it.
#include <string>

namespace volpaint {

// A voxel offset from the sample, in voxels along x, y and z.
struct Offset {
    int dx = 0, dy = 0, dz = 0;
    bool operator==(const Offset&) const = default;
};

enum class InputKind {
    Tap,                // channel `channel` of the voxel at `offset` (the sample's own at 0, 0, 0)
    GradientMagnitude,  // central differences of channel 0, scaled by the spacing
    Position,           // the coordinate along `axis`, scaled to [0, 1]
    PositionSquared,    // (2 * position - 1)^2 along `axis`
    PositionSine,       // sin(2^octave * pi * position) along `axis`
    PositionCosine,     // cos(2^octave * pi * position) along `axis`
};

struct FeatureInput {
    InputKind kind = InputKind::Tap;
    int channel = 0;  // Tap
    Offset offset{};  // Tap
    int axis = 0;     // Position, PositionSquared, PositionSine, PositionCosine: 0 x, 1 y, 2 z
    int octave = 0;   // PositionSine, PositionCosine: the frequency is 2^octave half periods

    // True for inputs that depend on the coordinate along `axis` only: fast paths fold them
    // into biases where that coordinate is constant, and bound them per brick.
    bool axis_only() const {
        return kind == InputKind::Position || kind == InputKind::PositionSquared ||
               kind == InputKind::PositionSine || kind == InputKind::PositionCosine;
    }
    // e.g. "value", "grad", "n+x1", "n-z2_g", "pos_x", "pos_y2", "pos_z_sin3"; `channels` adds a
    // colour suffix.
    std::string name(int channels) const;
    bool operator==(const FeatureInput&) const = default;
};

}  // namespace volpaint
