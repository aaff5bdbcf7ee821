#pragma once
// An open file descriptor, closed when it goes.
#include <cstdint>
#include <string>

namespace volpaint {

class FileDescriptor {
  public:
    // Opens `path` read-only; throws VolumeError naming it.
    explicit FileDescriptor(const std::string& path);
    ~FileDescriptor();
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    int get() const { return fd_; }
    std::uint64_t size() const;

  private:
    int fd_ = -1;
};

}  // namespace volpaint
