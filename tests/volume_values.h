#pragma once
// A volume's values as floats, whatever type stores them: what tests compare volumes by.
#include <vector>

#include "common/volume/volume.h"

namespace volpaint::test {

inline std::vector<float> values_of(const Volume& v) {
    std::vector<float> out(v.value_count());
    v.values(0, out);
    return out;
}

}  // namespace volpaint::test
