#pragma once
// How many bytes a zlib or gzip stream stored in a file inflates to, counted in a fixed buffer
// (nothing is kept), for readers that inflate into a buffer of the size a header promised and
// leave a short stream's remainder unfilled (ITK's MetaImage).
#include <cstdint>
#include <string>

namespace volpaint {

struct InflatedSize {
    std::uint64_t bytes = 0;  // inflated, up to the stop
    bool complete = false;    // the stream ended properly (not cut short, not corrupt)
    std::string problem;      // why not, when it did not
};

// Inflates `length` bytes of `path` from `offset` (to its end when length is 0), stopping once
// more than `stop_after` bytes came out. Throws VolumeError naming `path` when it cannot be read.
InflatedSize inflated_size(const std::string& path, std::uint64_t offset, std::uint64_t length,
                           std::uint64_t stop_after);

}  // namespace volpaint
