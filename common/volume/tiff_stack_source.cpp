#include "common/volume/tiff_stack_source.h"

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "common/base/volume_error.h"
#include "common/volume/itk_reader.h"
#include "common/volume/read_checks.h"
#include "common/volume/tiff_pages.h"
#include "common/volume/voxel_file_layout.h"

namespace volpaint {

namespace {

struct PageKind {
    std::uint32_t width = 0, height = 0, rows_per_strip = 0;
    std::uint16_t samples = 1, bits = 0, format = SAMPLEFORMAT_UINT, planar = PLANARCONFIG_CONTIG;
    bool tiled = false;
    float x_resolution = 0, y_resolution = 0;
};

PageKind kind_of(TIFF* tiff) {
    PageKind k;
    TIFFGetField(tiff, TIFFTAG_IMAGEWIDTH, &k.width);
    TIFFGetField(tiff, TIFFTAG_IMAGELENGTH, &k.height);
    TIFFGetFieldDefaulted(tiff, TIFFTAG_SAMPLESPERPIXEL, &k.samples);
    TIFFGetFieldDefaulted(tiff, TIFFTAG_BITSPERSAMPLE, &k.bits);
    TIFFGetFieldDefaulted(tiff, TIFFTAG_SAMPLEFORMAT, &k.format);
    TIFFGetFieldDefaulted(tiff, TIFFTAG_PLANARCONFIG, &k.planar);
    TIFFGetFieldDefaulted(tiff, TIFFTAG_ROWSPERSTRIP, &k.rows_per_strip);
    k.rows_per_strip = std::min(k.rows_per_strip, k.height);
    k.tiled = TIFFIsTiled(tiff);
    return k;
}

std::optional<DataType> type_of(const PageKind& k) {
    if (k.samples == 3 && k.bits == 8 && k.format == SAMPLEFORMAT_UINT) return DataType::RGB24;
    if (k.samples != 1) return std::nullopt;
    if (k.bits == 8) return k.format == SAMPLEFORMAT_INT ? DataType::Int8 : DataType::UInt8;
    if (k.bits == 16) return k.format == SAMPLEFORMAT_INT ? DataType::Int16 : DataType::UInt16;
    if (k.bits == 32 && k.format == SAMPLEFORMAT_IEEEFP) return DataType::Float32;
    return std::nullopt;
}

bool readable(const PageKind& k) {
    return !k.tiled && k.planar == PLANARCONFIG_CONTIG && k.rows_per_strip > 0 && type_of(k);
}

std::vector<std::string> stack_files(const std::string& path) {
    return std::filesystem::is_directory(path) ? tiff_folder_files(path)
                                               : std::vector<std::string>{path};
}

}  // namespace

bool tiff_stack_readable(const std::string& path) {
    const TiffHandle tiff(stack_files(path).front());
    return readable(kind_of(tiff.get()));
}

TiffStackSource::TiffStackSource(const std::string& path, const std::optional<Spacing>& spacing)
    : path_(path), files_(stack_files(path)) {
    check_tiff_pages_agree(files_);
    open_.emplace(files_.front());
    TIFF* first = open_->get();
    const PageKind kind = kind_of(first);
    if (!readable(kind))
        throw VolumeError(files_.front(),
                          "page 0 is tiled, planar or of a sample type that cannot be read in "
                          "pieces");
    rows_per_strip_ = kind.rows_per_strip;
    if (files_.size() > 1) {
        for (std::size_t f = 0; f < files_.size(); ++f) pages_.push_back({f, 0});
        open_.reset();
    } else {
        do {
            if (!is_thumbnail(first)) pages_.push_back({0, TIFFCurrentDirOffset(first)});
        } while (TIFFReadDirectory(first));
    }
    layout_.type = *type_of(kind);
    layout_.channels = layout_.type == DataType::RGB24 ? 3 : 1;
    // The voxel size ITK's reader gives load_volume (the resolution tags, else 1).
    layout_.spacing = spacing
                          ? *spacing
                          : spacing_of(read_itk_header(files_.front(), ItkFormat::Tiff, {}).affine);
    layout_.levels = {SourceLevel{
        .dims = {kind.width, kind.height, static_cast<std::int64_t>(pages_.size())},
        .factor = {1, 1, 1},
        .chunk = {static_cast<int>(kind.width), static_cast<int>(kind.rows_per_strip), 1}}};
}

void TiffStackSource::read_plane(TIFF* tiff, const VoxelBox& box, std::int64_t z,
                                 std::byte* out) const {
    const std::size_t voxel = voxel_bytes(layout_);
    const std::int64_t width = layout_.dims().x;
    const std::size_t row_bytes = static_cast<std::size_t>(box.hi[0] - box.lo[0]) * voxel;
    std::vector<std::byte> strip(static_cast<std::size_t>(TIFFStripSize(tiff)));
    const auto first = static_cast<std::uint32_t>(box.lo[1] / rows_per_strip_);
    const auto last = static_cast<std::uint32_t>((box.hi[1] - 1) / rows_per_strip_);
    for (std::uint32_t s = first; s <= last; ++s) {
        if (TIFFReadEncodedStrip(tiff, s, strip.data(), static_cast<tmsize_t>(strip.size())) < 0)
            throw VolumeError(files_[pages_[static_cast<std::size_t>(z)].file],
                              "page " + std::to_string(z) + ", strip " + std::to_string(s) +
                                  " cannot be decoded");
        const std::int64_t strip_y = std::int64_t{s} * rows_per_strip_;
        const std::int64_t lo = std::max(box.lo[1], strip_y);
        const std::int64_t hi = std::min(box.hi[1], strip_y + rows_per_strip_);
        for (std::int64_t y = lo; y < hi; ++y)
            std::memcpy(
                out + static_cast<std::size_t>(y - box.lo[1]) * row_bytes,
                strip.data() + static_cast<std::size_t>((y - strip_y) * width + box.lo[0]) * voxel,
                row_bytes);
    }
}

void TiffStackSource::read(int level, const VoxelBox& box, std::span<std::byte> out) const {
    check_read(layout_, level, box, out.size(), path_);
    if (box.empty()) return;
    const std::size_t plane_bytes = static_cast<std::size_t>(box.hi[0] - box.lo[0]) *
                                    static_cast<std::size_t>(box.hi[1] - box.lo[1]) *
                                    voxel_bytes(layout_);
    const std::lock_guard lock(mutex_);
    for (std::int64_t z = box.lo[2]; z < box.hi[2]; ++z) {
        const Page& page = pages_[static_cast<std::size_t>(z)];
        std::byte* to = out.data() + static_cast<std::size_t>(z - box.lo[2]) * plane_bytes;
        if (open_) {
            if (!TIFFSetSubDirectory(open_->get(), page.offset))
                throw VolumeError(path_, "page " + std::to_string(z) + " cannot be found");
            read_plane(open_->get(), box, z, to);
        } else {
            const TiffHandle tiff(files_[page.file]);
            read_plane(tiff.get(), box, z, to);
        }
    }
}

}  // namespace volpaint
