#pragma once
// What load_volume says of a file it refuses ("" when it loads), for tests of refusals.
#include <string>

#include "common/base/volume_error.h"
#include "common/volume/volume_io.h"

namespace volpaint::testing {

inline std::string volume_load_error(const std::string& path) {
    try {
        load_volume(path);
    } catch (const VolumeError& e) {
        return e.what();
    }
    return "";
}

}  // namespace volpaint::testing
