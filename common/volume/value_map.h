#pragma once
// How a stored voxel becomes the value every consumer sees: NIfTI's scl_slope / scl_inter (value =
// stored * slope + inter, in double, then rounded once to float). Every path from stored voxels to
// values (decoding a file, a brick, a row of the classifier, the shader's scale and offset) goes
// through value(), so a uint16 volume and its float32 copy give the same values bit for bit.
#include <cstdint>

namespace volpaint {

struct ValueMap {
    float slope = 0, inter = 0;  // slope 0: the stored values are the values (NIfTI's rule)

    bool identity() const { return slope == 0.0f || (slope == 1.0f && inter == 0.0f); }
    template <typename T>
    float value(T stored) const {
        const double v = static_cast<double>(stored);
        return static_cast<float>(identity() ? v : v * slope + inter);
    }
    bool operator==(const ValueMap&) const = default;
};

}  // namespace volpaint
