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
};

// Called on the writing thread with the fraction (0..1] of all levels' voxels written; it may
// throw to stop the write, leaving the partial file for the next run to finish.
using BdvProgress = std::function<void(double)>;

// The HDF5 file beside OUT.xml: OUT.h5.
std::string bdv_hdf5_path(const std::string& xml_path);

// Throws VolumeError naming the output (or the source) and the reason.
void write_bdv(const VoxelSource& source, const std::string& xml_path,
               const BdvProgress& progress = {}, const BdvWriteOptions& options = {});

}  // namespace volpaint
