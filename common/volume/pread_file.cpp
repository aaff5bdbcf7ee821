#include "common/volume/pread_file.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <vector>

#include "common/base/volume_error.h"

namespace volpaint {

namespace {

// A strided run spanning at most this many bytes is read whole and picked from; wider ones are
// read element by element.
constexpr std::uint64_t kSpanRead = std::uint64_t{1} << 20;

}  // namespace

PreadFile::PreadFile(const std::string& path) : path_(path), fd_(path) {}

void PreadFile::read_at(std::uint64_t offset, std::size_t bytes, std::byte* out) const {
    while (bytes > 0) {
        const ssize_t got = ::pread(fd_.get(), out, bytes, static_cast<off_t>(offset));
        if (got < 0 && errno == EINTR) continue;
        if (got <= 0)
            throw VolumeError(path_, "read failed at byte " + std::to_string(offset) + ": " +
                                         (got < 0 ? std::strerror(errno) : "the file ended"));
        bytes -= static_cast<std::size_t>(got);
        offset += static_cast<std::uint64_t>(got);
        out += got;
    }
}

void PreadFile::gather(std::uint64_t first, std::int64_t stride, std::size_t count,
                       std::size_t element_bytes, std::byte* out) const {
    if (count == 0) return;
    if (stride == static_cast<std::int64_t>(element_bytes))
        return read_at(first, count * element_bytes, out);
    const std::int64_t last =
        static_cast<std::int64_t>(first) + stride * static_cast<std::int64_t>(count - 1);
    const auto lo = static_cast<std::uint64_t>(std::min<std::int64_t>(first, last));
    const auto span =
        static_cast<std::uint64_t>(std::max<std::int64_t>(first, last)) - lo + element_bytes;
    if (span > kSpanRead) {
        for (std::size_t i = 0; i < count; ++i, out += element_bytes)
            read_at(first + stride * static_cast<std::int64_t>(i), element_bytes, out);
        return;
    }
    std::vector<std::byte> run(span);
    read_at(lo, span, run.data());
    const std::byte* from = run.data() + (first - lo);
    for (std::size_t i = 0; i < count; ++i, from += stride, out += element_bytes)
        std::memcpy(out, from, element_bytes);
}

}  // namespace volpaint
