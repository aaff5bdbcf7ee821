#include "common/volume/child_read.h"

#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <type_traits>

#include "common/base/volume_error.h"

namespace volpaint {

namespace {

// What the child leaves at the start of the memfd; the volume's voxels or the error's texts
// follow it. Both sides are one binary, so the layout is the struct's own.
struct Result {
    std::int32_t status = 0;  // 0: a volume, 1: an error
    std::int64_t dims[3] = {0, 0, 0};
    std::int32_t channels = 1;
    Spacing spacing;
    Orientation orientation;
    DataType datatype = DataType::Float32;
    DataType stored_type = DataType::Float32;
    ValueMap map;
    float original_min = 0, original_max = 0;
    std::int64_t nonfinite_count = 0;
    float window_center = 0, window_width = 0;
    std::uint64_t text_bytes[2] = {0, 0};  // a volume: its path; an error: its file and reason
};
static_assert(std::is_trivially_copyable_v<Result>);

class Fd {
  public:
    explicit Fd(int fd) : fd_(fd) {}
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;
    ~Fd() {
        if (fd_ >= 0) ::close(fd_);
    }
    int get() const { return fd_; }

  private:
    int fd_;
};

bool write_all(int fd, const void* data, std::size_t bytes) {
    const char* p = static_cast<const char*>(data);
    while (bytes > 0) {
        const ssize_t n = ::write(fd, p, bytes);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n;
        bytes -= static_cast<std::size_t>(n);
    }
    return true;
}

bool write_volume(int fd, const Volume& v) {
    Result r;
    r.dims[0] = v.dims().x;
    r.dims[1] = v.dims().y;
    r.dims[2] = v.dims().z;
    r.channels = v.channels();
    r.spacing = v.spacing();
    r.orientation = v.orientation;
    r.datatype = v.source.datatype;
    r.stored_type = v.stored_type();
    r.map = v.value_map();
    r.original_min = v.source.original_min;
    r.original_max = v.source.original_max;
    r.nonfinite_count = v.source.nonfinite_count;
    r.window_center = v.source.window_center;
    r.window_width = v.source.window_width;
    r.text_bytes[0] = v.source.path.size();
    return write_all(fd, &r, sizeof r) && write_all(fd, v.source.path.data(), r.text_bytes[0]) &&
           write_all(fd, v.stored().data(), v.memory_bytes());
}

bool write_error(int fd, const std::string& file, const std::string& reason) {
    Result r;
    r.status = 1;
    r.text_bytes[0] = file.size();
    r.text_bytes[1] = reason.size();
    return write_all(fd, &r, sizeof r) && write_all(fd, file.data(), file.size()) &&
           write_all(fd, reason.data(), reason.size());
}

// The child: never returns, never runs the parent's exit handlers or destructors.
[[noreturn]] void run_child(int fd, const std::string& path, const std::function<Volume()>& read) {
    bool written = false;
    try {
        written = write_volume(fd, read());
    } catch (const VolumeError& e) {
        const std::string what = e.what();
        written =
            write_error(fd, e.path(), what.substr(std::min(what.size(), e.path().size() + 2)));
    } catch (const std::exception& e) {
        written = write_error(fd, path, e.what());
    } catch (...) {
    }
    ::_exit(written ? 0 : 1);
}

// The memfd mapped read-only, unmapped when it goes.
class Mapping {
  public:
    Mapping(int fd, std::size_t bytes) : bytes_(bytes) {
        data_ = ::mmap(nullptr, bytes, PROT_READ, MAP_SHARED | MAP_POPULATE, fd, 0);
        if (data_ == MAP_FAILED) data_ = nullptr;
    }
    Mapping(const Mapping&) = delete;
    Mapping& operator=(const Mapping&) = delete;
    ~Mapping() {
        if (data_) ::munmap(data_, bytes_);
    }
    const char* data() const { return static_cast<const char*>(data_); }

  private:
    void* data_ = nullptr;
    std::size_t bytes_;
};

Volume volume_from(const Result& r, const char* text, const char* voxels) {
    const Dims dims{r.dims[0], r.dims[1], r.dims[2]};
    Volume v(dims, r.channels, r.spacing, r.stored_type, r.map);
    std::memcpy(v.stored().data(), voxels, v.memory_bytes());
    v.orientation = r.orientation;
    v.source.path.assign(text, r.text_bytes[0]);
    v.source.datatype = r.datatype;
    v.source.original_min = r.original_min;
    v.source.original_max = r.original_max;
    v.source.nonfinite_count = r.nonfinite_count;
    v.source.window_center = r.window_center;
    v.source.window_width = r.window_width;
    return v;
}

Volume take_result(int fd, const std::string& path) {
    const off_t size = ::lseek(fd, 0, SEEK_END);
    if (size < static_cast<off_t>(sizeof(Result)))
        throw VolumeError(path, "the reading process ended without a result");
    const Mapping mapped(fd, static_cast<std::size_t>(size));
    if (!mapped.data())
        throw VolumeError(path, std::string("cannot map the read voxels: ") + std::strerror(errno));
    Result r;
    std::memcpy(&r, mapped.data(), sizeof r);
    const char* text = mapped.data() + sizeof r;
    if (r.status != 0)
        throw VolumeError(std::string(text, r.text_bytes[0]),
                          std::string(text + r.text_bytes[0], r.text_bytes[1]));
    return volume_from(r, text, text + r.text_bytes[0]);
}

int wait_for(pid_t child) {
    int status = 0;
    while (::waitpid(child, &status, 0) < 0)
        if (errno != EINTR) return -1;
    return status;
}

}  // namespace

Volume read_in_child(const std::string& path, const std::function<Volume()>& read,
                     const std::string& died) {
    const Fd fd(::memfd_create("volpaint-volume", MFD_CLOEXEC));
    if (fd.get() < 0) return read();
    const pid_t child = ::fork();
    if (child < 0) return read();
    if (child == 0) run_child(fd.get(), path, read);
    const int status = wait_for(child);
    if (status < 0)
        throw VolumeError(path, "lost the reading process: " + std::string(std::strerror(errno)));
    if (WIFSIGNALED(status))
        throw VolumeError(path, died + " (" + ::sigdescr_np(WTERMSIG(status)) + ")");
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw VolumeError(path, "the reading process could not hand its result back");
    return take_result(fd.get(), path);
}

}  // namespace volpaint
