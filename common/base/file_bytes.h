#pragma once
// Whole-file reads and atomic writes, with gzip handled transparently (by the gzip magic, not the
// name) and a size limit that refuses a file, or a gzip bomb, before it exhausts memory.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace volpaint {

// Reads `path`, inflating it if it is gzip. Throws VolumeError when the file is missing,
// unreadable, a corrupt or truncated gzip stream, or larger than max_bytes once inflated.
std::vector<std::uint8_t> read_file_bytes(const std::string& path, std::uint64_t max_bytes);

// Inflates a gzip stream held in memory; `name` is used in error messages.
std::vector<std::uint8_t> gunzip(std::span<const std::uint8_t> compressed, const std::string& name,
                                 std::uint64_t max_bytes);

// Writes `bytes` to `path` (gzip-compressed when `compress`) through a temporary file, fsync and
// rename, so a crash never leaves a half-written file under the final name. `mode` is the new
// file's permission bits (before the umask): 0600 for a private key.
void write_file_atomically(const std::string& path, std::span<const std::uint8_t> bytes,
                           bool compress, unsigned mode = 0644);
// A file written piece by piece, as its pieces are made, under a temporary name; commit()
// fsyncs it and renames it into place. Destroyed without commit() (an exception on the way) it
// removes the temporary file, so the final name never holds a half-written file.
class AtomicFileWriter {
  public:
    explicit AtomicFileWriter(std::string path, unsigned mode = 0644);
    ~AtomicFileWriter();
    AtomicFileWriter(const AtomicFileWriter&) = delete;
    AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

    // Appends `bytes` and starts their write-back to the disk at once, so that commit()'s fsync
    // waits for little when the pieces came over seconds (an export compressing).
    void write(std::span<const std::uint8_t> bytes);
    void commit();

  private:
    [[noreturn]] void fail(const std::string& what);

    std::string path_, temporary_;
    int fd_ = -1;
    std::uint64_t written_ = 0;
};

bool is_gzip(std::span<const std::uint8_t> bytes);

}  // namespace volpaint
