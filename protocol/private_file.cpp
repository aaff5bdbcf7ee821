#include "protocol/private_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "common/base/user_dirs.h"
#include "protocol/log_text.h"

namespace volpaint::protocol {

namespace {

// A closed descriptor on every way out.
class Descriptor {
  public:
    explicit Descriptor(int fd) : fd_(fd) {}
    ~Descriptor() {
        if (fd_ >= 0) ::close(fd_);
    }
    Descriptor(const Descriptor&) = delete;
    Descriptor& operator=(const Descriptor&) = delete;
    int get() const { return fd_; }

  private:
    int fd_;
};

std::string octal_mode(mode_t mode) {
    char text[8];
    std::snprintf(text, sizeof text, "%04o", static_cast<unsigned>(mode & 07777));
    return text;
}

[[noreturn]] void refuse(const std::filesystem::path& path, const std::string& why) {
    throw std::runtime_error(quoted_path(path) + ": " + why);
}

[[noreturn]] void refuse_errno(const std::filesystem::path& path, const std::string& doing) {
    const int error = errno;
    if (error == ELOOP)
        refuse(path, "is a symbolic link; refusing to follow it (name the file itself)");
    refuse(path, doing + ": " + std::strerror(error));
}

// Refuses an open file whose status `readers` does not allow.
void check_file_status(const std::filesystem::path& path, const struct stat& st, Readers readers) {
    if (!S_ISREG(st.st_mode)) refuse(path, "is not a regular file");
    if (st.st_uid != ::geteuid())
        refuse(path, "is owned by uid " + std::to_string(st.st_uid) + ", not by this user (uid " +
                         std::to_string(::geteuid()) + ")");
    const mode_t loose = readers == Readers::OwnerOnly ? 077 : 022;
    if ((st.st_mode & loose) != 0)
        refuse(path, "permissions " + octal_mode(st.st_mode) + " are too open (" +
                         (readers == Readers::OwnerOnly ? "others may read this private key"
                                                        : "others may change whom it trusts") +
                         "); fix with: chmod " + (readers == Readers::OwnerOnly ? "600" : "go-w") +
                         " " + quoted_path(path));
}

void check_folder_of(const std::filesystem::path& file, Readers readers) {
    const auto folder = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
    secure_private_dir(folder, readers);
}

}  // namespace

std::string quoted_path(const std::filesystem::path& path) {
    std::string text = "'";  // appended: GCC 12 warns (-Wrestrict) on "literal" + std::string
    return text.append(log_safe(path.string(), 4096)).append("'");
}

void secure_private_dir(const std::filesystem::path& dir, Readers readers) {
    struct stat st {};
    if (::lstat(dir.c_str(), &st) != 0) {
        if (errno != ENOENT) refuse_errno(dir, "cannot read the folder's status");
        make_private_dir(dir);
        return;
    }
    if (S_ISLNK(st.st_mode) && ::stat(dir.c_str(), &st) != 0)
        refuse_errno(dir, "cannot follow the folder's link");
    if (!S_ISDIR(st.st_mode)) refuse(dir, "is not a folder");
    const mode_t loose = readers == Readers::OwnerOnly ? 077 : 022;
    if ((st.st_mode & loose) == 0) return;
    if (st.st_uid == ::geteuid()) {  // ours: tightened, as make_private_dir would have made it
        if (::chmod(dir.c_str(), st.st_mode & 07777 & ~loose) != 0)
            refuse_errno(dir, "permissions " + octal_mode(st.st_mode) +
                                  " are too open and cannot be tightened");
        return;
    }
    if ((st.st_mode & 022) != 0 && (st.st_mode & S_ISVTX) == 0)
        refuse(dir, "folder permissions " + octal_mode(st.st_mode) +
                        " let others replace its files, and it is not this user's; keep the "
                        "file in a folder of your own");
}

std::optional<std::string> read_private_file(const std::filesystem::path& file, Readers readers,
                                             std::size_t max_bytes) {
    const Descriptor fd(::open(file.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK));
    if (fd.get() < 0) {
        if (errno == ENOENT) return std::nullopt;
        refuse_errno(file, "cannot open");
    }
    struct stat st {};
    if (::fstat(fd.get(), &st) != 0) refuse_errno(file, "cannot read its status");
    check_file_status(file, st, readers);
    check_folder_of(file, readers);
    if (static_cast<std::uint64_t>(st.st_size) > max_bytes)
        refuse(file, std::to_string(st.st_size) + " bytes, more than the " +
                         std::to_string(max_bytes) + " such a file may have");
    std::string text(static_cast<std::size_t>(st.st_size), '\0');
    std::size_t got = 0;
    while (got < text.size()) {
        const ssize_t n = ::read(fd.get(), text.data() + got, text.size() - got);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) refuse_errno(file, "cannot read");
        if (n == 0) break;
        got += static_cast<std::size_t>(n);
    }
    text.resize(got);
    return text;
}

void append_private_file(const std::filesystem::path& file, std::string_view text) {
    check_folder_of(file, Readers::Anyone);
    const Descriptor fd(::open(
        file.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK, 0600));
    if (fd.get() < 0) refuse_errno(file, "cannot open for appending");
    struct stat st {};
    if (::fstat(fd.get(), &st) != 0) refuse_errno(file, "cannot read its status");
    check_file_status(file, st, Readers::Anyone);
    std::size_t put = 0;
    while (put < text.size()) {
        const ssize_t n = ::write(fd.get(), text.data() + put, text.size() - put);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) refuse_errno(file, "cannot append");
        put += static_cast<std::size_t>(n);
    }
}

}  // namespace volpaint::protocol
