#pragma once
// Writes a VoxelSource as BigDataViewer's XML + HDF5 (what Fiji's BigDataViewer opens): its
// pyramid (pyramid.h) as /t00000/s00/<level>/cells, chunked, /s00/resolutions and
// /s00/subdivisions, the voxel size in the XML. BigDataViewer's HDF5 holds one channel of uint16
// voxels (in int16 datasets, its convention): uint8 and uint16 sources are written as they are,
// int8 and int16 ones shifted by 128 or 32768 into uint16, the shift kept as a value map in
// /s00's attributes (volpaint_slope, volpaint_inter) so volpaint reads back the same values;
// other types are refused.
//
// Chunk by chunk, never a level whole: level 0 from the source, level k+1 from level k as
// written. Resumable: the file is written as OUT.h5.partial, each level's dataset counting its
// finished chunks in an attribute after they are flushed; a run cut off (killed, or stopped by a
// throwing progress callback) is continued by the next run on the same source, which gives the
// same bytes as one uninterrupted run. Only at the end are OUT.h5 and OUT.xml put in place
// (renamed), so no partial output ever carries the final names.
//
// The same writer makes volpaint's pyramid caches (pyramid_source.h): the levels 1.. of a source
// that has only level 0, in its stored type, laid out as a BigDataViewer file whose level 0 is
// the source's level 1 (so Fiji opens a cache of a uint8 or uint16 file as a half-size volume).
//
// Memory: level 0 read a row of chunks at a time (at most 64 MiB, chunk_row_reader.h), one chunk
// of the level written and its 2x2x2 box of the level below (at 64^3 uint16 under 5 MiB),
// HDF5's chunk cache of each open dataset (16 MiB), and what the source holds (a file read in
// place: nothing, or its mapped pages where it fits the memory budget; a streamed .nii.gz: one
// slab of planes).
#include <cstddef>
#include <functional>
#include <string>

#include "common/volume/voxel_source.h"

namespace volpaint {

struct BdvWriteOptions {
    // The chunk edge of every level: 64 matches volpaint's bricks (kBrickEdge), so a brick read
    // is one chunk; BigDataViewer reads any chunk shape.
    int chunk = 64;
    int max_levels = 0;  // 0: halve until every dim is at most kPyramidTop
    std::string unit = "mm";
    // The order level 0's chunks are written in: slabs along this axis (0 x, 1 y, 2 z), the
    // slowest, descending when `slab_descending`, so a source read front to back (a streamed
    // .nii.gz, whose file planes may run along another axis or backwards) is read once in its
    // own order. The other levels are read from the file and go in the grid's order.
    int slab_axis = 2;
    bool slab_descending = false;
};

// Called on the writing thread with the fraction (0..1] of all levels' voxels written; it may
// throw to stop the write, leaving the partial file for the next run to finish.
using BdvProgress = std::function<void(double)>;

// The HDF5 file beside OUT.xml: OUT.h5.
std::string bdv_hdf5_path(const std::string& xml_path);

// Throws VolumeError naming the output (or the source) and the reason.
void write_bdv(const VoxelSource& source, const std::string& xml_path,
               const BdvProgress& progress = {}, const BdvWriteOptions& options = {});

// The box of level 0's i-th chunk in the order write_bdv writes them (the options' slabs, x
// fastest within each): what a pass over a streamed source before the write (finding its value
// range) follows too.
VoxelBox bdv_chunk_box(const Dims& level0, std::int64_t i, const BdvWriteOptions& options = {});

// The dataset of a level: /t00000/s00/<level>/cells.
std::string bdv_cells_dataset(std::size_t level);

// The root attribute holding what a file was written from (its signature): a partial file with
// another one is started over; a pyramid cache with another one is stale.
inline constexpr const char* kBdvSignatureAttribute = "volpaint_bdv_source";

// The signature of the pyramid cache of `source`; `identity` says which input it was made from
// (pyramid_cache_path.h: path, size, modification time).
std::string pyramid_cache_signature(const VoxelSource& source, const std::string& identity,
                                    const BdvWriteOptions& options = {});

// Levels 1.. of `source` (level 0 only is read) as a pyramid cache at `xml_path` + its .h5:
// datasets of the source's stored type (uint16 in int16, rgb24 as uint8 with a channel axis),
// the file's level k the source's level k + 1. Resumable and renamed into place as write_bdv.
// Throws VolumeError naming the output (or the source) and the reason.
void write_pyramid_cache(const VoxelSource& source, const std::string& xml_path,
                         const std::string& identity, const BdvProgress& progress = {},
                         const BdvWriteOptions& options = {});

}  // namespace volpaint
