#pragma once
// Which voxel offsets ("taps") a scalar scene fetches, and how they are packed four to an RGBA
// texel: texture 0 holds (v, +x, +y, +z), texture 1 (-x, -y, -z, +x2), texture 2
// (+y2, +z2, -x2, -y2), texture 3 (-z2). A packed texel trilinearly filtered at p equals the
// shifted fetches at p, so one RGBA fetch replaces four single-channel ones (on llvmpipe every
// 3-D fetch costs about the same whatever its channel count).
#include "common/features/features.h"

namespace volpaint {

constexpr int kTapCount = 13;
constexpr int kTapsPerTexture = 4;

Offset tap_offset(int tap);
// The tap holding the given offset; throws std::invalid_argument for one not in the layout.
int tap_of(Offset offset);

struct TapNeeds {
    bool value = false;    // tap 0
    bool forward = false;  // taps 1-3
    bool central = false;  // taps 4-6 (with 1-3)
    bool second = false;   // taps 7-12
    // Number of packed textures that hold every needed tap (0 when none is needed).
    int texture_count() const;
};

}  // namespace volpaint
