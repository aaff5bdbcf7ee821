#include "common/volume/tiff_pages.h"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <optional>

#include "common/base/volume_error.h"
#include "common/volume/tiff_handle.h"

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

PageLayout layout_of(TIFF* tiff) {
    PageLayout p;
    TIFFGetField(tiff, TIFFTAG_IMAGEWIDTH, &p.width);
    TIFFGetField(tiff, TIFFTAG_IMAGELENGTH, &p.height);
    TIFFGetFieldDefaulted(tiff, TIFFTAG_SAMPLESPERPIXEL, &p.samples);
    TIFFGetFieldDefaulted(tiff, TIFFTAG_BITSPERSAMPLE, &p.bits);
    TIFFGetFieldDefaulted(tiff, TIFFTAG_SAMPLEFORMAT, &p.format);
    return p;
}

// Checks each page of `file` against `first` (set from the first page seen).
void check_file(const std::string& file, std::optional<PageLayout>& first, std::string& first_at) {
    const TiffHandle tiff(file);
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
    if (!tiff.complaint().empty())
        throw VolumeError(file, "page " + std::to_string(page) + ": " + tiff.complaint());
}

}  // namespace

std::vector<std::string> tiff_folder_files(const std::string& folder) {
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        const auto ext = entry.path().extension().string();
        if (entry.is_regular_file() && (ext == ".tif" || ext == ".tiff" || ext == ".TIF"))
            files.push_back(entry.path().string());
    }
    if (files.empty()) throw VolumeError(folder, "no .tif or .tiff files in this folder");
    std::sort(files.begin(), files.end());
    return files;
}

void check_tiff_pages_agree(const std::vector<std::string>& files) {
    std::optional<PageLayout> first;
    std::string first_at;
    for (const auto& file : files) check_file(file, first, first_at);
}

}  // namespace volpaint
