#include "common/volume/mapped_file.h"

#include <sys/mman.h>

#include <cerrno>
#include <cstring>

#include "common/base/volume_error.h"
#include "common/volume/file_descriptor.h"

namespace volpaint {

MappedFile::MappedFile(const std::string& path, std::uint64_t bytes)
    : path_(path), bytes_(static_cast<std::size_t>(bytes)) {
    if (bytes_ == 0) return;        // nothing to map; gather is never asked for a byte
    const FileDescriptor fd(path);  // the mapping outlives the descriptor
    void* at = ::mmap(nullptr, bytes_, PROT_READ, MAP_SHARED, fd.get(), 0);
    if (at == MAP_FAILED)
        throw VolumeError(path, std::string("cannot map into memory: ") + std::strerror(errno));
    data_ = static_cast<const std::byte*>(at);
}

MappedFile::~MappedFile() {
    if (data_) ::munmap(const_cast<std::byte*>(data_), bytes_);
}

void MappedFile::gather(std::uint64_t first, std::int64_t stride, std::size_t count,
                        std::size_t element_bytes, std::byte* out) const {
    if (stride == static_cast<std::int64_t>(element_bytes)) {
        std::memcpy(out, data_ + first, count * element_bytes);
        return;
    }
    const std::byte* from = data_ + first;
    for (std::size_t i = 0; i < count; ++i, from += stride, out += element_bytes)
        std::memcpy(out, from, element_bytes);
}

}  // namespace volpaint
