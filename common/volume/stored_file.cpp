#include "common/volume/stored_file.h"

#include "common/base/volume_error.h"
#include "common/volume/file_descriptor.h"
#include "common/volume/mapped_file.h"
#include "common/volume/pread_file.h"

namespace volpaint {

std::unique_ptr<StoredFile> open_stored_file(const std::string& path, std::uint64_t needed_bytes,
                                             const std::string& what, FileAccess access) {
    const std::uint64_t held = FileDescriptor(path).size();
    if (held < needed_bytes)
        throw VolumeError(path, "truncated: " + what + " need the file's first " +
                                    std::to_string(needed_bytes) + " bytes, it holds " +
                                    std::to_string(held));
    if (access == FileAccess::Pread) return std::make_unique<PreadFile>(path);
    return std::make_unique<MappedFile>(path, needed_bytes);
}

}  // namespace volpaint
