#include "common/base/whole_line.h"

#include <unistd.h>

#include <cerrno>
#include <string>

namespace volpaint {

namespace {

// A FILE without a descriptor (open_memstream, as tests use) takes the bytes in one fwrite.
void write_locked(std::FILE* file, std::string_view text) {
    std::fflush(file);  // what it buffered goes first, as its own write
    const int fd = ::fileno(file);
    if (fd < 0) {
        std::fwrite(text.data(), 1, text.size(), file);
        std::fflush(file);
        return;
    }
    while (!text.empty()) {
        const ssize_t n = ::write(fd, text.data(), text.size());
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return;  // a log that cannot be written is not worth an exception
        text.remove_prefix(static_cast<std::size_t>(n));
    }
}

}  // namespace

void write_at_once(std::FILE* file, std::string_view text) {
    ::flockfile(file);
    write_locked(file, text);
    ::funlockfile(file);
}

void write_whole_line(std::FILE* file, std::string_view text) {
    std::string line(text);
    line += '\n';
    write_at_once(file, line);
}

}  // namespace volpaint
