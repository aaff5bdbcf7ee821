#pragma once
// HDF5 volumes read box by box (hyperslabs of the dataset's chunks, never the whole dataset):
// plain 3-D datasets (z, y, x in C order), ilastik exports (axes from the dataset's "axistags"
// attribute: zyxc, tzyxc or any order; the first time point), and BigDataViewer's XML + HDF5
// (its pyramid's levels: factors from /s00/resolutions, chunks from /s00/subdivisions; uint16
// voxels kept in int16 datasets, read as uint16 as BigDataViewer does).
#include <memory>
#include <string>

#include "common/volume/volume_io.h"
#include "common/volume/voxel_source.h"

namespace volpaint {

// *.h5, *.hdf5, *.hdf, *.ilp, or a BigDataViewer *.xml.
bool is_hdf5_path(const std::string& path);

// `dataset` picks one of several ("" : the file's only volume, or its BigDataViewer pyramid;
// several and none chosen: the VolumeError lists them). A chunk never written reads as the
// dataset's fill value (0 unless its writer chose another), as h5py and BigDataViewer read it.
// options.spacing, where given, replaces the file's voxel size. Throws VolumeError naming the
// file, the dataset and the reason.
std::unique_ptr<VoxelSource> open_hdf5_source(const std::string& path,
                                              const std::string& dataset = "",
                                              const LoadOptions& options = {});

}  // namespace volpaint
