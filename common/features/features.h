#pragma once
// The CPU expression of every input kind (see common/features/feature_input.h), and raw feature
// vectors of single voxels in FeatureSpec order: the plain reference that training samples come
// from and that every fast path (CPU classifier, shader, occupancy bounds) is tested against.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>

#include "common/features/feature_spec.h"
#include "common/features/position_box.h"
#include "common/volume/volume.h"

namespace volpaint {

// The value at (x, y, z) with each coordinate clamped into the volume, as a GL texture with
// CLAMP_TO_EDGE sampled at voxel centres reads it.
inline float clamped_value(const Volume& v, std::int64_t x, std::int64_t y, std::int64_t z, int c) {
    const Dims& d = v.dims();
    return v.at(std::clamp<std::int64_t>(x, 0, d.x - 1), std::clamp<std::int64_t>(y, 0, d.y - 1),
                std::clamp<std::int64_t>(z, 0, d.z - 1), c);
}

// Central-difference gradient magnitude of channel 0 (divided by 2 * spacing along each axis),
// in double: values near +-1e30 would overflow float.
inline float gradient_magnitude(const Volume& v, std::int64_t x, std::int64_t y, std::int64_t z) {
    const Spacing& s = v.spacing();
    auto diff = [&](std::int64_t ax, std::int64_t ay, std::int64_t az, float h) {
        return (double(clamped_value(v, x + ax, y + ay, z + az, 0)) -
                double(clamped_value(v, x - ax, y - ay, z - az, 0))) /
               (2.0 * h);
    };
    const double gx = diff(1, 0, 0, s.x), gy = diff(0, 1, 0, s.y), gz = diff(0, 0, 1, s.z);
    return static_cast<float>(std::sqrt(gx * gx + gy * gy + gz * gz));
}

// Index i of n along an axis (a voxel centre; fractional between centres), scaled so that the
// first centre is 0 and the last 1 (0 when n is 1).
inline float normalised_position(float i, std::int64_t n) {
    return n > 1 ? i / static_cast<float>(n - 1) : 0.0f;
}

// The angular frequency of a position encoding at `octave`: 2^octave half periods over [0, 1].
inline float encoding_frequency(int octave) {
    return std::ldexp(3.14159265358979f, octave);
}

// An axis-only input (FeatureInput::axis_only) at normalised position p along its axis.
inline float axis_input(const FeatureInput& in, float p) {
    switch (in.kind) {
        case InputKind::PositionSquared: {
            const float c = 2.0f * p - 1.0f;
            return c * c;
        }
        case InputKind::PositionSine:
            return std::sin(encoding_frequency(in.octave) * p);
        case InputKind::PositionCosine:
            return std::cos(encoding_frequency(in.octave) * p);
        case InputKind::Position:
        case InputKind::Tap:  // not axis-only: never asked
        case InputKind::GradientMagnitude:
            break;
    }
    return p;
}

struct Interval {
    float lo, hi;
};

// The range of sin(t) over angles t in [a, b] (a <= b), widened by a little float slack so a
// bound still holds where another sine (a GPU's) rounds differently.
Interval sine_range(double a, double b);

// The range of axis_input over positions [lo, hi] (lo <= hi), for bounds per brick.
inline Interval axis_input_range(const FeatureInput& in, float lo, float hi) {
    constexpr double kQuarterTurn = 1.57079632679489662;
    const double w = encoding_frequency(in.octave);
    switch (in.kind) {
        case InputKind::PositionSquared: {
            const float a = 2.0f * lo - 1.0f, b = 2.0f * hi - 1.0f;
            const float top = std::max(a * a, b * b);
            return {a <= 0.0f && b >= 0.0f ? 0.0f : std::min(a * a, b * b), top};
        }
        case InputKind::PositionSine:
            return sine_range(w * lo, w * hi);
        case InputKind::PositionCosine:  // cos(t) = sin(t + pi / 2)
            return sine_range(w * lo + kQuarterTurn, w * hi + kQuarterTurn);
        case InputKind::Position:
        case InputKind::Tap:  // not axis-only: never asked
        case InputKind::GradientMagnitude:
            break;
    }
    return {lo, hi};
}

// The raw value of one input at voxel (x, y, z), which lies inside the volume; position inputs
// from the voxel's position clamped into `box`.
inline float input_value(const Volume& v, const FeatureInput& in, std::int64_t x, std::int64_t y,
                         std::int64_t z, const PositionBox& box = {}) {
    switch (in.kind) {
        case InputKind::Tap:
            return clamped_value(v, x + in.offset.dx, y + in.offset.dy, z + in.offset.dz,
                                 in.channel);
        case InputKind::GradientMagnitude:
            return gradient_magnitude(v, x, y, z);
        case InputKind::Position:
        case InputKind::PositionSquared:
        case InputKind::PositionSine:
        case InputKind::PositionCosine: {
            const std::int64_t at[3] = {x, y, z};
            const Dims g = v.grid_dims();
            const std::int64_t n[3] = {g.x, g.y, g.z};
            const float p = normalised_position(
                static_cast<float>(v.grid_index(in.axis, at[in.axis])), n[in.axis]);
            return axis_input(in, box.clamp(in.axis, p));
        }
    }
    return 0.0f;
}

// How far from a voxel its inputs read (the largest tap offset along any axis, 1 for the
// gradient): a window read with this reach around a box gives its voxels their whole-volume
// features (common/volume/volume_window.h).
inline std::int64_t voxel_reach(std::span<const FeatureInput> inputs) {
    std::int64_t reach = 0;
    for (const FeatureInput& in : inputs) {
        if (in.kind == InputKind::GradientMagnitude) reach = std::max<std::int64_t>(reach, 1);
        if (in.kind == InputKind::Tap)
            reach = std::max<std::int64_t>(
                {reach, std::abs(in.offset.dx), std::abs(in.offset.dy), std::abs(in.offset.dz)});
    }
    return reach;
}

// Writes one raw value per input for voxel (x, y, z) into out (at least inputs.size() long);
// a network's own box (WeightSet::box) when the features are for classifying, not training.
void extract_features(const Volume& volume, std::span<const FeatureInput> inputs, std::int64_t x,
                      std::int64_t y, std::int64_t z, std::span<float> out,
                      const PositionBox& box = {});
// The same for spec.inputs(); loops over many voxels should take the list once and call the above.
void extract_features(const Volume& volume, const FeatureSpec& spec, std::int64_t x, std::int64_t y,
                      std::int64_t z, std::span<float> out);

}  // namespace volpaint
