#include "common/volume/volume_summary.h"

#include <cstdio>

namespace volpaint {

std::string describe(const Volume& v) {
    char line[512];
    const Dims d = v.dims();
    const Spacing s = v.spacing();
    std::snprintf(line, sizeof line,
                  "%s: %lld x %lld x %lld voxels, spacing %g x %g x %g mm, %d channel%s, %s, "
                  "values %g .. %g",
                  v.source.path.c_str(), static_cast<long long>(d.x), static_cast<long long>(d.y),
                  static_cast<long long>(d.z), s.x, s.y, s.z, v.channels(),
                  v.channels() == 1 ? "" : "s", to_string(v.source.datatype).c_str(),
                  v.source.original_min, v.source.original_max);
    std::string text = line;
    std::snprintf(line, sizeof line, "\n  held as %s: %zu bytes, %zu per voxel",
                  to_string(v.stored_type()).c_str(), v.memory_bytes(),
                  v.value_bytes() * static_cast<std::size_t>(v.channels()));
    text += line;
    if (v.source.nonfinite_count > 0)
        text += "\n  warning: " + std::to_string(v.source.nonfinite_count) +
                " NaN/Inf voxels were replaced by the lowest finite value";
    return text;
}

}  // namespace volpaint
