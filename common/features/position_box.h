#pragma once
// Where a network's position inputs may look: the painted region's box (plus a margin) in
// normalised position units (FeatureSpec: 0 at the first voxel centre, 1 at the last). Every
// consumer, CPU and shader alike, clamps a voxel's position into it before computing the
// position inputs (position, its square, its encodings), so past the paint the network sees the
// box's face, never a position it was not trained near: no wedge of "material" in an unpainted
// corner of the volume. The default, [0, 1] on each axis, clamps nothing. Each material's
// weights carry their own (common/learning/weight_set.h).
#include <array>
#include <cmath>

namespace volpaint {

struct PositionBox {
    std::array<float, 3> lo{0, 0, 0};
    std::array<float, 3> hi{1, 1, 1};

    float clamp(int axis, float p) const { return std::fmin(std::fmax(p, lo[axis]), hi[axis]); }
    // 0 <= lo <= hi <= 1 on every axis (false for NaN).
    bool valid() const {
        for (int a = 0; a < 3; ++a)
            if (!(lo[a] >= 0 && lo[a] <= hi[a] && hi[a] <= 1)) return false;
        return true;
    }
    bool operator==(const PositionBox&) const = default;
};

}  // namespace volpaint
