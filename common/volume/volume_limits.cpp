#include "common/volume/volume_limits.h"

#include "common/base/volume_error.h"

namespace volpaint {

namespace {

std::uint64_t checked_bytes(Dims d, int channels, std::uint64_t value_bytes, std::uint64_t limit,
                            const std::string& path, const std::string& as) {
    std::uint64_t n = 1;
    for (std::int64_t v : {d.x, d.y, d.z, std::int64_t{channels}}) {
        if (v <= 0) throw VolumeError(path, "dimensions must be positive");
        if (__builtin_mul_overflow(n, static_cast<std::uint64_t>(v), &n))
            throw VolumeError(path, "dimensions " + std::to_string(d.x) + " x " +
                                        std::to_string(d.y) + " x " + std::to_string(d.z) +
                                        " overflow 64 bits");
    }
    if (__builtin_mul_overflow(n, value_bytes, &n))
        throw VolumeError(path, "dimensions " + to_string(d) + " overflow 64 bits");
    if (n > limit)
        throw VolumeError(path, "volume needs " + std::to_string(n) + " bytes " + as +
                                    ", over the memory limit of " + std::to_string(limit) +
                                    " bytes");
    return n;
}

}  // namespace

std::uint64_t memory_limit_of(const LoadOptions& options) {
    return options.max_bytes ? options.max_bytes : default_memory_limit();
}

std::uint64_t checked_float_bytes(Dims d, int channels, std::uint64_t limit,
                                  const std::string& path) {
    return checked_bytes(d, channels, 4, limit, path, "as float32");
}

std::uint64_t checked_stored_bytes(Dims d, int channels, std::uint64_t value_bytes,
                                   std::uint64_t limit, const std::string& path) {
    return checked_bytes(d, channels, value_bytes, limit, path,
                         "as stored (" + std::to_string(value_bytes) + " bytes a value)");
}

std::uint64_t checked_kept_bytes(Dims d, int channels, DataType file_type, std::uint64_t limit,
                                 const std::string& path) {
    const DataType kept = kept_type(file_type);
    if (kept == DataType::Float32) return checked_float_bytes(d, channels, limit, path);
    return checked_stored_bytes(d, channels, kept == DataType::RGB24 ? 1 : bytes_per_voxel(kept),
                                limit, path);
}

}  // namespace volpaint
