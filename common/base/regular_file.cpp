#include "common/base/regular_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "common/base/volume_error.h"

namespace volpaint {

namespace {

std::string kind_of(mode_t mode) {
    if (S_ISDIR(mode)) return "is a folder";
    if (S_ISFIFO(mode)) return "is a FIFO (named pipe), not a regular file";
    if (S_ISCHR(mode)) return "is a character device, not a regular file";
    if (S_ISBLK(mode)) return "is a block device, not a regular file";
    if (S_ISSOCK(mode)) return "is a socket, not a regular file";
    return "is not a regular file";
}

}  // namespace

std::optional<std::string> not_a_regular_file(const std::string& path) {
    // stat first: opening a device can itself act (a watchdog, a tape), so only what claims to
    // be a regular file is opened, with O_NONBLOCK so that a FIFO swapped in meanwhile does not
    // wait for a writer; the descriptor's own mode is the answer.
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
        return std::string("cannot open: ") +
               (errno == ENOENT || errno == ENOTDIR ? "no such file" : std::strerror(errno));
    if (!S_ISREG(st.st_mode)) return kind_of(st.st_mode);
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) return std::string("cannot open: ") + std::strerror(errno);
    const int rc = ::fstat(fd, &st);
    ::close(fd);
    if (rc != 0 || !S_ISREG(st.st_mode)) return kind_of(st.st_mode);
    return std::nullopt;
}

void require_regular_file(const std::string& path) {
    if (auto why = not_a_regular_file(path)) throw VolumeError(path, *why);
}

}  // namespace volpaint
