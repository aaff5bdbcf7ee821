#pragma once
// A file mapped read-only into memory (mmap): reads are copies out of the page cache, with no
// system call once a page is resident. Opened through open_stored_file (stored_file.h), which
// checks the file's size first.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/volume/stored_file.h"

namespace volpaint {

class MappedFile final : public StoredFile {
  public:
    // Maps the first `bytes` bytes of `path` (which holds at least that many).
    MappedFile(const std::string& path, std::uint64_t bytes);
    ~MappedFile() override;
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    void gather(std::uint64_t first, std::int64_t stride, std::size_t count,
                std::size_t element_bytes, std::byte* out) const override;
    const std::string& path() const override { return path_; }

  private:
    std::string path_;
    const std::byte* data_ = nullptr;
    std::size_t bytes_ = 0;
};

}  // namespace volpaint
