#include "common/features/feature_input.h"

#include <cstdlib>

namespace volpaint {

namespace {
// "+x1" for (1, 0, 0), "-z2" for (0, 0, -2): the one axis a neighbour tap moves along.
std::string offset_name(Offset o) {
    const int d[3] = {o.dx, o.dy, o.dz};
    for (int a = 0; a < 3; ++a)
        if (d[a] != 0) return {d[a] > 0 ? '+' : '-', "xyz"[a], char('0' + std::abs(d[a]))};
    return "";
}
}  // namespace

// Built by appending: GCC 12 at -O3 warns falsely (-Wrestrict) on `"literal" + std::string`.
std::string FeatureInput::name(int channels) const {
    std::string n;
    switch (kind) {
        case InputKind::Tap:
            n = offset == Offset{} ? "value" : "n";
            n += offset_name(offset);
            if (channels > 1) (n += '_') += "rgb"[channel];
            return n;
        case InputKind::GradientMagnitude:
            return "grad";
        case InputKind::Position:
        case InputKind::PositionSquared:
        case InputKind::PositionSine:
        case InputKind::PositionCosine:
            (n = "pos_") += "xyz"[axis];
            if (kind == InputKind::PositionSquared) n += '2';
            if (kind == InputKind::PositionSine) (n += "_sin") += std::to_string(octave);
            if (kind == InputKind::PositionCosine) (n += "_cos") += std::to_string(octave);
            return n;
    }
    return n;
}

}  // namespace volpaint
