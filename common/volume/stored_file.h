#pragma once
// A file of stored voxels as the file sources read it: runs of equally spaced elements copied out
// by byte offset. Two ways to get them: the file mapped into memory (mapped_file.h) or read with
// pread (pread_file.h); the sources do not care which, so the two can be measured against each
// other on the same reads.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace volpaint {

class StoredFile {
  public:
    virtual ~StoredFile() = default;
    // Copies `count` elements of `element_bytes` each into `out` (contiguous), element i from
    // byte `first + i * stride` of the file (stride may be negative). Every byte lies inside the
    // size checked when the file was opened. Safe to call from several threads at once.
    virtual void gather(std::uint64_t first, std::int64_t stride, std::size_t count,
                        std::size_t element_bytes, std::byte* out) const = 0;
    virtual const std::string& path() const = 0;
};

enum class FileAccess { Mapped, Pread };

// Opens `path` for reads of its first `needed_bytes` bytes. Throws VolumeError naming the file
// when it cannot be opened or holds fewer bytes (`what` says what they are, e.g. "the voxels the
// header declares at offset 352"), so no read ever passes its end: a mapped file's page past
// the end would be SIGBUS, not an error.
std::unique_ptr<StoredFile> open_stored_file(const std::string& path, std::uint64_t needed_bytes,
                                             const std::string& what,
                                             FileAccess access = FileAccess::Mapped);

}  // namespace volpaint
