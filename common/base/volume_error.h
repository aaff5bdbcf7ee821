#pragma once
#include <stdexcept>
#include <string>

namespace volpaint {

// Every failure to read or write a volume: the message names the file and the reason.
class VolumeError : public std::runtime_error {
  public:
    VolumeError(const std::string& path, const std::string& reason)
        : std::runtime_error(path + ": " + reason), path_(path) {}
    const std::string& path() const { return path_; }

  private:
    std::string path_;
};

}  // namespace volpaint
