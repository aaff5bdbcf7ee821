#pragma once
// A TIFF file opened with libtiff, its complaints kept for the refusal instead of printed on
// stderr, closed when it goes.
#include <string>

#include <tiffio.h>

namespace volpaint {

class TiffHandle {
  public:
    // Throws VolumeError naming the file when libtiff cannot open it.
    explicit TiffHandle(const std::string& path);
    ~TiffHandle();
    TiffHandle(const TiffHandle&) = delete;
    TiffHandle& operator=(const TiffHandle&) = delete;

    TIFF* get() const { return tiff_; }
    // libtiff's last error ("" when none); warnings are dropped.
    const std::string& complaint() const { return complaint_; }

  private:
    std::string complaint_, warning_;
    TIFF* tiff_ = nullptr;
};

// A reduced-resolution page (a thumbnail), which a stack of slices leaves out.
bool is_thumbnail(TIFF* tiff);

}  // namespace volpaint
