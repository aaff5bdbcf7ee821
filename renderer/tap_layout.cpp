#include "renderer/tap_layout.h"

#include <stdexcept>
#include <string>

namespace volpaint {

Offset tap_offset(int tap) {
    static constexpr Offset kTaps[kTapCount] = {
        {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1},  {-1, 0, 0}, {0, -1, 0}, {0, 0, -1},
        {2, 0, 0}, {0, 2, 0}, {0, 0, 2}, {-2, 0, 0}, {0, -2, 0}, {0, 0, -2}};
    if (tap < 0 || tap >= kTapCount)
        throw std::invalid_argument("tap index out of range: " + std::to_string(tap));
    return kTaps[tap];
}

int tap_of(Offset o) {
    for (int t = 0; t < kTapCount; ++t) {
        const Offset c = tap_offset(t);
        if (c.dx == o.dx && c.dy == o.dy && c.dz == o.dz) return t;
    }
    throw std::invalid_argument("offset not in the tap layout");
}

int TapNeeds::texture_count() const {
    if (second) return 4;
    if (central) return 2;
    if (value || forward) return 1;
    return 0;
}

}  // namespace volpaint
