#pragma once
// Coarser levels for a file that has only level 0 (a big .nii, raw, .mha, .nrrd, TIFF stack or
// single-dataset HDF5 read in place), so an overview can start from a coarse level and slicing
// can go coarse first. ensure_pyramid builds the levels 1.. once (2x2x2 means, pyramid.h) into a
// chunked cache file in BigDataViewer's layout (write_pyramid_cache, bdv_writer.h) where
// pyramid_cache_path.h says, with progress and resumable; the PyramidSource then serves level 0
// from the original file and the coarser levels from the cache.
//
// Only levels >= 1 are cached: level 0 is read in place already, and a copy of it would take
// 8 / 7 of the input's size on disk and most of the write; the coarser levels take 1 / 7.
#include <memory>
#include <string>
#include <vector>

#include "common/volume/bdv_writer.h"
#include "common/volume/hdf5_file.h"
#include "common/volume/volume_io.h"
#include "common/volume/voxel_source.h"

namespace volpaint {

class PyramidSource final : public VoxelSource {
  public:
    // Throws VolumeError naming the cache's file when it cannot be read, or its levels disagree
    // with the base's pyramid (pyramid_dims): their number, dims or stored type. (A cut file
    // HDF5 refuses to open: its end lies short of what its superblock declares.)
    PyramidSource(std::shared_ptr<const VoxelSource> base, const std::string& cache_xml);

    const SourceLayout& layout() const override { return layout_; }
    void read(int level, const VoxelBox& box, std::span<std::byte> out) const override;
    std::string name() const override { return base_->name(); }
    const std::string& cache_file() const { return h5_; }

  private:
    std::shared_ptr<const VoxelSource> base_;
    std::string h5_;
    hdf5::File file_;
    std::vector<hdf5::Dataset> levels_;  // the base's levels 1..
    DataType dataset_type_;
    SourceLayout layout_;
};

// The base with the levels of the cache at `cache_xml` (PyramidSource's checks).
std::unique_ptr<VoxelSource> open_pyramid(std::shared_ptr<const VoxelSource> base,
                                          const std::string& cache_xml);

// `source` (read from `input`) with coarser levels: itself when it has several levels already or
// is no larger than one brick; else its cache (`cache_xml`, default pyramid_cache_xml(input), per
// dataset of an HDF5 file), used when it was made from the same input (identity and layout) and is
// well formed, else (missing, stale, mismatched, truncated) built anew, a partial build of the same
// input continued; a second process asking meanwhile waits for the first's build (a lock file
// under the user cache dir). `progress` as write_bdv's: it may throw to stop, leaving the partial
// file for the next call. Throws VolumeError naming the file and the reason.
std::shared_ptr<const VoxelSource> ensure_pyramid(std::shared_ptr<const VoxelSource> source,
                                                  const std::string& input,
                                                  const BdvProgress& progress = {},
                                                  const std::string& cache_xml = "");

// open_cached_source with coarser levels: the file's source (open_source) given its pyramid
// (ensure_pyramid, `progress` as there) where it is read from disk, behind a BrickCache of the
// memory budget. A volume held in memory gets neither (its voxels would be held twice).
std::unique_ptr<VoxelSource> open_pyramid_source(const std::string& path,
                                                 const LoadOptions& options = {},
                                                 const BdvProgress& progress = {});

}  // namespace volpaint
