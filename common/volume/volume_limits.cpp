#include "common/volume/volume_limits.h"

#include "common/base/volume_error.h"

namespace volpaint {

std::uint64_t memory_limit_of(const LoadOptions& options) {
    return options.max_bytes ? options.max_bytes : default_memory_limit();
}

std::uint64_t checked_float_bytes(Dims d, int channels, std::uint64_t limit,
                                  const std::string& path) {
    std::uint64_t n = 1;
    for (std::int64_t v : {d.x, d.y, d.z, std::int64_t{channels}, std::int64_t{4}}) {
        if (v <= 0) throw VolumeError(path, "dimensions must be positive");
        if (__builtin_mul_overflow(n, static_cast<std::uint64_t>(v), &n))
            throw VolumeError(path, "dimensions " + std::to_string(d.x) + " x " +
                                        std::to_string(d.y) + " x " + std::to_string(d.z) +
                                        " overflow 64 bits");
    }
    if (n > limit)
        throw VolumeError(path, "volume needs " + std::to_string(n) +
                                    " bytes as float32, over the "
                                    "memory limit of " +
                                    std::to_string(limit) + " bytes");
    return n;
}

}  // namespace volpaint
