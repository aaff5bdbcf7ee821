#include "common/volume/tiff_handle.h"

#include <cstdarg>
#include <cstdio>
#include <memory>

#include "common/base/volume_error.h"

namespace volpaint {

namespace {

int quiet_handler(TIFF*, void* user, const char*, const char* format, va_list args) {
    char line[256];
    std::vsnprintf(line, sizeof line, format, args);
    *static_cast<std::string*>(user) = line;
    return 1;
}

}  // namespace

TiffHandle::TiffHandle(const std::string& path) {
    std::unique_ptr<TIFFOpenOptions, void (*)(TIFFOpenOptions*)> options(TIFFOpenOptionsAlloc(),
                                                                         TIFFOpenOptionsFree);
    TIFFOpenOptionsSetErrorHandlerExtR(options.get(), quiet_handler, &complaint_);
    TIFFOpenOptionsSetWarningHandlerExtR(options.get(), quiet_handler, &warning_);
    tiff_ = TIFFOpenExt(path.c_str(), "r", options.get());
    if (!tiff_) throw VolumeError(path, "not a readable TIFF file: " + complaint_);
}

TiffHandle::~TiffHandle() {
    TIFFClose(tiff_);
}

bool is_thumbnail(TIFF* tiff) {
    std::uint32_t type = 0;
    return TIFFGetField(tiff, TIFFTAG_SUBFILETYPE, &type) && (type & FILETYPE_REDUCEDIMAGE);
}

}  // namespace volpaint
