#include "common/volume/file_descriptor.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "common/base/volume_error.h"

namespace volpaint {

FileDescriptor::FileDescriptor(const std::string& path) : fd_(::open(path.c_str(), O_RDONLY)) {
    if (fd_ < 0) throw VolumeError(path, std::string("cannot open: ") + std::strerror(errno));
}

FileDescriptor::~FileDescriptor() {
    ::close(fd_);
}

std::uint64_t FileDescriptor::size() const {
    struct stat st {};
    if (::fstat(fd_, &st) != 0) return 0;
    return static_cast<std::uint64_t>(st.st_size);
}

}  // namespace volpaint
