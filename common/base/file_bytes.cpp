#include "common/base/file_bytes.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>

#include <zlib.h>

#include "common/base/byte_stream.h"
#include "common/base/regular_file.h"
#include "common/base/volume_error.h"

namespace volpaint {

namespace {

std::string errno_text() {
    return std::strerror(errno);
}

}  // namespace

bool is_gzip(std::span<const std::uint8_t> bytes) {
    return bytes.size() >= 2 && bytes[0] == 0x1f && bytes[1] == 0x8b;
}

std::vector<std::uint8_t> gunzip(std::span<const std::uint8_t> compressed, const std::string& name,
                                 std::uint64_t max_bytes) {
    ByteStream in = ByteStream::over(compressed, name);
    return read_all(in, max_bytes);
}

std::vector<std::uint8_t> read_file_bytes(const std::string& path, std::uint64_t max_bytes) {
    require_regular_file(path);
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw VolumeError(path, "cannot open: " + errno_text());
    const auto size = static_cast<std::uint64_t>(in.tellg());
    if (size > max_bytes)
        throw VolumeError(path, "file of " + std::to_string(size) +
                                    " bytes exceeds the memory limit of " +
                                    std::to_string(max_bytes) + " bytes");
    std::vector<std::uint8_t> bytes(size);
    in.seekg(0);
    if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)))
        throw VolumeError(path, "read failed: " + errno_text());
    if (is_gzip(bytes)) return gunzip(bytes, path, max_bytes);
    return bytes;
}

namespace {

std::vector<std::uint8_t> gzip_bytes(std::span<const std::uint8_t> bytes, const std::string& path) {
    z_stream zs{};
    if (deflateInit2(&zs, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
        throw VolumeError(path, "cannot start gzip deflate");
    std::vector<std::uint8_t> out(deflateBound(&zs, bytes.size()) + 64);
    zs.next_in = const_cast<Bytef*>(bytes.data());
    zs.avail_in = static_cast<uInt>(bytes.size());
    zs.next_out = out.data();
    zs.avail_out = static_cast<uInt>(out.size());
    const int rc = deflate(&zs, Z_FINISH);
    out.resize(zs.total_out);
    deflateEnd(&zs);
    if (rc != Z_STREAM_END) throw VolumeError(path, "gzip compression failed");
    return out;
}

}  // namespace

void write_file_atomically(const std::string& path, std::span<const std::uint8_t> bytes,
                           bool compress, unsigned mode) {
    std::vector<std::uint8_t> packed;
    if (compress) {
        packed = gzip_bytes(bytes, path);
        bytes = packed;
    }
    AtomicFileWriter file(path, mode);
    file.write(bytes);
    file.commit();
}

AtomicFileWriter::AtomicFileWriter(std::string path, unsigned mode)
    : path_(std::move(path)), temporary_(path_ + ".tmp-" + std::to_string(::getpid())) {
    fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, static_cast<mode_t>(mode));
    if (fd_ < 0) throw VolumeError(path_, "cannot create " + temporary_ + ": " + errno_text());
}

AtomicFileWriter::~AtomicFileWriter() {
    if (fd_ < 0) return;  // committed, or failed and cleaned up
    ::close(fd_);
    ::unlink(temporary_.c_str());
}

void AtomicFileWriter::fail(const std::string& what) {
    const std::string why = what + ": " + errno_text();
    ::close(fd_);
    fd_ = -1;
    ::unlink(temporary_.c_str());
    throw VolumeError(path_, why);
}

void AtomicFileWriter::write(std::span<const std::uint8_t> bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) fail("write failed");
        done += static_cast<std::size_t>(n);
    }
    // Only a hint (the kernel would otherwise hold the pages until fsync or its 30 s timer), so
    // its failure is not one.
    ::sync_file_range(fd_, static_cast<off_t>(written_), static_cast<off_t>(bytes.size()),
                      SYNC_FILE_RANGE_WRITE);
    written_ += bytes.size();
}

void AtomicFileWriter::commit() {
    if (::fsync(fd_) != 0) fail("fsync failed");
    if (::close(fd_) != 0) {
        fd_ = -1;
        ::unlink(temporary_.c_str());
        throw VolumeError(path_, "close failed: " + errno_text());
    }
    fd_ = -1;
    if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
        const std::string why = errno_text();
        ::unlink(temporary_.c_str());
        throw VolumeError(path_, "rename failed: " + why);
    }
}

}  // namespace volpaint
