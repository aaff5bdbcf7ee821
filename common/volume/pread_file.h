#pragma once
// A file read with pread: one system call per contiguous run, into the caller's buffer. The
// baseline the mapped file (mapped_file.h) is measured against, and the way to read a file
// whose pages should not stay mapped.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/volume/file_descriptor.h"
#include "common/volume/stored_file.h"

namespace volpaint {

class PreadFile final : public StoredFile {
  public:
    explicit PreadFile(const std::string& path);

    void gather(std::uint64_t first, std::int64_t stride, std::size_t count,
                std::size_t element_bytes, std::byte* out) const override;
    const std::string& path() const override { return path_; }

  private:
    void read_at(std::uint64_t offset, std::size_t bytes, std::byte* out) const;

    std::string path_;
    FileDescriptor fd_;
};

}  // namespace volpaint
