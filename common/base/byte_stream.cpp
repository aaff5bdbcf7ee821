#include "common/base/byte_stream.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <zlib.h>

#include "common/base/regular_file.h"
#include "common/base/volume_error.h"

namespace volpaint {

namespace {
constexpr std::size_t kReadPiece = 256 * 1024;
constexpr std::size_t kMemoryPiece = std::size_t{1} << 30;  // zlib counts input in 32 bits
}  // namespace

// Where the stored bytes come from: a file read a piece at a time, or a buffer.
struct ByteStream::Source {
    int fd = -1;
    std::vector<std::uint8_t> buffer;         // a file's last piece
    std::span<const std::uint8_t> rest;       // a buffer's bytes not yet handed out
    std::span<const std::uint8_t> pending{};  // handed out by fill(), not yet used

    ~Source() {
        if (fd >= 0) ::close(fd);
    }

    // The next piece into `pending`; false at the end.
    bool fill(const std::string& name) {
        if (fd < 0) {
            pending = rest.first(std::min(rest.size(), kMemoryPiece));
            rest = rest.subspan(pending.size());
            return !pending.empty();
        }
        const ssize_t n = read_some(buffer.data(), buffer.size(), name);
        pending = std::span<const std::uint8_t>(buffer.data(), static_cast<std::size_t>(n));
        return n > 0;
    }

    ssize_t read_some(std::uint8_t* into, std::size_t bytes, const std::string& name) const {
        for (;;) {
            const ssize_t n = ::read(fd, into, bytes);
            if (n >= 0) return n;
            if (errno != EINTR)
                throw VolumeError(name, std::string("read failed: ") + std::strerror(errno));
        }
    }
};

struct ByteStream::Inflater {
    z_stream zs{};
    bool member_done = false;
    explicit Inflater(const std::string& name) {
        // 15 + 32: a gzip or zlib header; each further gzip member restarts it (inflateReset).
        if (inflateInit2(&zs, 15 + 32) != Z_OK) throw VolumeError(name, "cannot start inflate");
    }
    ~Inflater() { inflateEnd(&zs); }
};

ByteStream::ByteStream(std::unique_ptr<Source> source, std::string name)
    : source_(std::move(source)), name_(std::move(name)) {
    if (!source_->fill(name_)) return;  // empty: plain, and at its end
    const auto head = source_->pending;
    if (head.size() >= 2 && head[0] == 0x1f && head[1] == 0x8b)
        inflater_ = std::make_unique<Inflater>(name_);
}

ByteStream::ByteStream(ByteStream&&) noexcept = default;
ByteStream& ByteStream::operator=(ByteStream&&) noexcept = default;
ByteStream::~ByteStream() = default;

ByteStream ByteStream::open_file(const std::string& path) {
    require_regular_file(path);  // a FIFO would block the read, /dev/zero never end it
    auto source = std::make_unique<Source>();
    // O_NONBLOCK: a FIFO swapped in after the check does not wait for a writer either (the
    // descriptor's own mode below refuses it); on a regular file the flag changes nothing.
    source->fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
    if (source->fd < 0)
        throw VolumeError(path, std::string("cannot open: ") + std::strerror(errno));
    struct stat st {};
    if (::fstat(source->fd, &st) != 0 || !S_ISREG(st.st_mode))
        throw VolumeError(path, "is not a regular file");
    source->buffer.resize(kReadPiece);
    return ByteStream(std::move(source), path);
}

ByteStream ByteStream::over(std::span<const std::uint8_t> bytes, std::string name) {
    auto source = std::make_unique<Source>();
    source->rest = bytes;
    return ByteStream(std::move(source), std::move(name));
}

bool ByteStream::compressed() const {
    return inflater_ != nullptr;
}

std::size_t ByteStream::read(std::span<std::uint8_t> out) {
    const std::size_t n = inflater_ ? inflate_into(out) : read_stored(out);
    position_ += n;
    return n;
}

std::uint64_t ByteStream::skip(std::uint64_t count) {
    std::vector<std::uint8_t> scratch(std::min<std::uint64_t>(count, kReadPiece));
    std::uint64_t done = 0;
    while (done < count) {
        const auto want = std::min<std::uint64_t>(count - done, scratch.size());
        const std::size_t n = read(std::span(scratch).first(want));
        done += n;
        if (n < want) break;
    }
    return done;
}

std::size_t ByteStream::read_stored(std::span<std::uint8_t> out) {
    std::size_t produced = 0;
    while (produced < out.size()) {
        Source& s = *source_;
        if (s.pending.empty()) {
            // A large read goes straight from the file into `out`, not through the buffer.
            if (s.fd >= 0 && out.size() - produced >= kReadPiece) {
                const ssize_t n = s.read_some(out.data() + produced, out.size() - produced, name_);
                if (n == 0) break;
                produced += static_cast<std::size_t>(n);
                continue;
            }
            if (!s.fill(name_)) break;
        }
        const std::size_t n = std::min(s.pending.size(), out.size() - produced);
        std::memcpy(out.data() + produced, s.pending.data(), n);
        s.pending = s.pending.subspan(n);
        produced += n;
    }
    return produced;
}

bool ByteStream::refill() {
    Source& s = *source_;
    if (s.pending.empty() && !s.fill(name_)) return false;
    inflater_->zs.next_in = const_cast<Bytef*>(s.pending.data());
    inflater_->zs.avail_in = static_cast<uInt>(s.pending.size());
    s.pending = {};
    return true;
}

std::size_t ByteStream::inflate_into(std::span<std::uint8_t> out) {
    z_stream& zs = inflater_->zs;
    std::size_t produced = 0;
    while (produced < out.size()) {
        if (inflater_->member_done) {
            if (zs.avail_in == 0 && !refill()) break;  // the last member ended: the stream's end
            if (inflateReset(&zs) != Z_OK) throw VolumeError(name_, "corrupt gzip stream");
            inflater_->member_done = false;
        }
        if (zs.avail_in == 0 && !refill())
            throw VolumeError(name_, "truncated gzip stream (ended after " +
                                         std::to_string(position_ + produced) + " inflated bytes)");
        zs.next_out = out.data() + produced;
        zs.avail_out = static_cast<uInt>(std::min<std::size_t>(out.size() - produced, 1u << 30));
        const int rc = inflate(&zs, Z_NO_FLUSH);
        produced = static_cast<std::size_t>(zs.next_out - out.data());
        if (rc == Z_STREAM_END) {
            inflater_->member_done = true;
        } else if (rc != Z_OK && rc != Z_BUF_ERROR) {
            throw VolumeError(name_, std::string("corrupt gzip stream: ") +
                                         (zs.msg ? zs.msg : "inflate error " + std::to_string(rc)));
        }
    }
    return produced;
}

std::vector<std::uint8_t> read_all(ByteStream& in, std::uint64_t max_bytes) {
    std::vector<std::uint8_t> out;
    std::size_t held = 0;
    for (;;) {
        if (held == out.size()) {
            if (out.size() > max_bytes)
                throw VolumeError(in.name(), "inflated data exceeds the memory limit of " +
                                                 std::to_string(max_bytes) + " bytes");
            // Grow by doubling, but never past one byte over the limit (which proves it passed).
            out.resize(std::min<std::uint64_t>(std::max<std::size_t>(2 * out.size(), 1 << 16),
                                               max_bytes + 1));
        }
        const std::size_t n = in.read(std::span(out).subspan(held));
        held += n;
        if (held < out.size()) break;
    }
    if (held > max_bytes)
        throw VolumeError(in.name(), "inflated data exceeds the memory limit of " +
                                         std::to_string(max_bytes) + " bytes");
    out.resize(held);
    return out;
}

}  // namespace volpaint
