#pragma once
// A VoxelSource over a TIFF stack: a folder of single-page TIFFs (in name order) or one
// multi-page TIFF, each page one z plane. A read decodes only the strips of the pages it covers,
// page by page, so a stack larger than memory is never held whole. The grid, spacing and
// orientation are load_volume's for the same stack (TIFF carries no world position: spacing alone,
// LoadOptions::spacing when given). Stripped pages of 8-, 16- or 32-bit samples (one, or three of
// 8 bits: RGB), stored contiguously; tiled pages are read whole by load_volume instead
// (tiff_stack_readable says which).
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "common/volume/tiff_handle.h"
#include "common/volume/volume_io.h"
#include "common/volume/voxel_source.h"

namespace volpaint {

class TiffStackSource final : public VoxelSource {
  public:
    // `path`: a .tif/.tiff file or a folder of them. Throws VolumeError naming the file and the
    // page when pages disagree (tiff_pages.h) or a page is of a kind it does not read.
    TiffStackSource(const std::string& path, const std::optional<Spacing>& spacing);

    const SourceLayout& layout() const override { return layout_; }
    void read(int level, const VoxelBox& box, std::span<std::byte> out) const override;
    std::string name() const override { return path_; }

  private:
    struct Page {
        std::size_t file = 0;      // in files_
        std::uint64_t offset = 0;  // of its directory, for a multi-page file
    };
    void read_plane(TIFF* tiff, const VoxelBox& box, std::int64_t z, std::byte* out) const;

    std::string path_;
    std::vector<std::string> files_;
    std::vector<Page> pages_;
    SourceLayout layout_;
    std::uint32_t rows_per_strip_ = 0;
    mutable std::mutex mutex_;                // libtiff's handles are not for several threads
    mutable std::optional<TiffHandle> open_;  // the multi-page file, kept open
};

// Whether the stack's pages are of the kind TiffStackSource reads (stripped, contiguous samples
// of a type a source presents).
bool tiff_stack_readable(const std::string& path);

}  // namespace volpaint
