#pragma once
// The voxels an engine paints, slices and classifies: a volume held whole, or a source too big
// to hold (its stored bytes over the memory budget), read in pieces. A source read in pieces
// comes with an overview: its finest level that fits kOverviewBytes, held
// whole, for what needs the whole volume at once: the 3-D pane, normalisation, the background
// prior's pool, the grey window, and a slicer's picture until its full-resolution plane is in.
// Copies share their voxels.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "common/volume/volume.h"
#include "common/volume/volume_io.h"
#include "common/volume/voxel_source.h"

namespace volpaint {

// What an overview may take: a 256^3 level of 16-bit voxels (a 2048^3 scan's level 3).
inline constexpr std::uint64_t kOverviewBytes = std::uint64_t(64) << 20;

class EngineVolume {
  public:
    explicit EngineVolume(std::shared_ptr<const Volume> held);
    // `source` is read in pieces, the bricks painted on through a BrickCache of `budget` bytes;
    // the overview (its finest level within `overview_bytes`) is read from it now.
    EngineVolume(std::shared_ptr<const VoxelSource> source, std::uint64_t budget,
                 std::uint64_t overview_bytes = kOverviewBytes);

    // Whether the volume is held whole; the rest of the interface holds either way.
    bool held() const { return held_ != nullptr; }
    // The volume held whole: throws std::logic_error naming the file for a source read in pieces.
    const Volume& volume() const;
    std::shared_ptr<const Volume> shared_volume() const { return held_; }

    // The whole volume where held, else the overview (spacing scaled by its level's factor).
    const Volume& overview() const { return *overview_; }
    std::shared_ptr<const Volume> shared_overview() const { return overview_; }
    // Level-0 voxels per overview voxel along each axis (1 where held).
    std::array<int, 3> overview_factor() const { return factor_; }

    // Level 0 and its pyramid: an InMemorySource over the volume where it is held. Slicers'
    // planes, exports and renderers' bricks read it directly: a plane spans a layer of bricks
    // 64 planes deep, so caching its bricks would hold 64 times the plane and, on the machine
    // measured, take four times as long to read (docs/large-volumes.md); the file's own chunk
    // cache (HDF5's) or the page cache (a mapped file) serve them.
    const VoxelSource& source() const { return *source_; }
    std::shared_ptr<const VoxelSource> shared_source() const { return source_; }
    // The same voxels through the brick cache: where paint lands, whose bricks a drag reads
    // again and again. The source itself where the volume is held.
    const VoxelSource& painted_source() const { return cached_ ? *cached_ : *source_; }

    const Dims& dims() const { return source_->layout().dims(); }
    int channels() const { return source_->layout().channels; }
    const Spacing& spacing() const { return source_->layout().spacing; }
    std::string name() const { return source_->name(); }

    // Level 0's value of channel `c` at a voxel (a read of one voxel where not held).
    float value(std::int64_t x, std::int64_t y, std::int64_t z, int c = 0) const;

  private:
    std::shared_ptr<const Volume> held_;
    std::shared_ptr<const VoxelSource> source_;
    std::shared_ptr<const VoxelSource> cached_;  // null where held
    std::shared_ptr<const Volume> overview_;
    std::array<int, 3> factor_{1, 1, 1};
};

// Opens `path` as open_source does; held whole (load_volume) where its stored voxels fit the
// memory budget or it cannot be read in pieces, else read in pieces, its brick cache taking the
// budget. A file read in pieces that has no coarser levels gets them once (ensure_pyramid in
// pyramid_source.h: a cache file beside it, built with `progress` and continued if cut off), so
// slicers, the 3-D pane and renderers start coarse. Throws VolumeError naming the file and the
// reason.
EngineVolume open_engine_volume(const std::string& path, const LoadOptions& load,
                                const std::function<void(double)>& pyramid_progress = {});

// describe() of the volume held, or for one read in pieces its grid, type, levels and overview.
std::string describe(const EngineVolume& volume);

// A short identity of a source read in pieces, without reading level 0 whole: XXH64 of its
// layout and of its overview's voxels, formatted as format_volume_hash formats a whole volume's.
std::string source_hash(const EngineVolume& volume);

}  // namespace volpaint
