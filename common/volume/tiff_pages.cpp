#include "common/volume/tiff_pages.h"

#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>

#include <tiffio.h>

#include "common/base/volume_error.h"

namespace volpaint {

namespace {

struct PageLayout {
    std::uint32_t width = 0, height = 0;
    std::uint16_t samples = 1, bits = 1, format = SAMPLEFORMAT_UINT;
    bool operator==(const PageLayout&) const = default;
};

std::string describe(const PageLayout& p) {
    return std::to_string(p.width) + " x " + std::to_string(p.height) + " pixels, " +
           std::to_string(p.samples) + " sample(s) of " + std::to_string(p.bits) +
           " bits (format " + std::to_string(p.format) + ")";
}

// libtiff's complaints go into the refusal, not to stderr.
int quiet_handler(TIFF*, void* user, const char*, const char* format, va_list args) {
    char line[256];
    std::vsnprintf(line, sizeof line, format, args);
    *static_cast<std::string*>(user) = line;
    return 1;
}

struct TiffCloser {
    void operator()(TIFF* tiff) const { TIFFClose(tiff); }
};

PageLayout layout_of(TIFF* tiff) {
    PageLayout p;
    TIFFGetField(tiff, TIFFTAG_IMAGEWIDTH, &p.width);
    TIFFGetField(tiff, TIFFTAG_IMAGELENGTH, &p.height);
    TIFFGetFieldDefaulted(tiff, TIFFTAG_SAMPLESPERPIXEL, &p.samples);
    TIFFGetFieldDefaulted(tiff, TIFFTAG_BITSPERSAMPLE, &p.bits);
    TIFFGetFieldDefaulted(tiff, TIFFTAG_SAMPLEFORMAT, &p.format);
    return p;
}

bool is_thumbnail(TIFF* tiff) {
    std::uint32_t type = 0;
    return TIFFGetField(tiff, TIFFTAG_SUBFILETYPE, &type) && (type & FILETYPE_REDUCEDIMAGE);
}

// Checks each page of `file` against `first` (set from the first page seen).
void check_file(const std::string& file, std::optional<PageLayout>& first, std::string& first_at) {
    std::string complaint;
    std::unique_ptr<TIFFOpenOptions, void (*)(TIFFOpenOptions*)> options(TIFFOpenOptionsAlloc(),
                                                                         TIFFOpenOptionsFree);
    TIFFOpenOptionsSetErrorHandlerExtR(options.get(), quiet_handler, &complaint);
    std::string warning;
    TIFFOpenOptionsSetWarningHandlerExtR(options.get(), quiet_handler, &warning);
    std::unique_ptr<TIFF, TiffCloser> tiff(TIFFOpenExt(file.c_str(), "r", options.get()));
    if (!tiff) throw VolumeError(file, "not a readable TIFF file: " + complaint);
    int page = 0;
    do {
        if (!is_thumbnail(tiff.get())) {
            const PageLayout here = layout_of(tiff.get());
            const std::string at = file + " page " + std::to_string(page);
            if (!first) {
                first = here;
                first_at = at;
            } else if (!(here == *first)) {
                throw VolumeError(file, "page " + std::to_string(page) + " is " + describe(here) +
                                            "; " + first_at + " is " + describe(*first) +
                                            ": every page of a stack must match");
            }
        }
        ++page;
    } while (TIFFReadDirectory(tiff.get()));
    if (!complaint.empty())
        throw VolumeError(file, "page " + std::to_string(page) + ": " + complaint);
}

}  // namespace

void check_tiff_pages_agree(const std::vector<std::string>& files) {
    std::optional<PageLayout> first;
    std::string first_at;
    for (const auto& file : files) check_file(file, first, first_at);
}

}  // namespace volpaint
