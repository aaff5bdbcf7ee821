#pragma once
// A volume file opened to be read in pieces (voxel_source.h). Uncompressed files are read in
// place: .nii and .hdr/.img, raw + JSON sidecar, .mha/.mhd and .nrrd/.nhdr with raw voxels in one
// file (file_voxel_source.h); TIFF stacks page by page (tiff_stack_source.h); HDF5, ilastik and
// BigDataViewer files chunk by chunk (hdf5_source.h). Every other file
// (.nii.gz, DICOM, compressed NRRD or MetaImage, Analyze) is loaded whole by load_volume and
// served from memory (in_memory_source.h). Each source presents the voxels, grid, spacing and
// orientation load_volume gives for the same file, with one difference: a source read in place
// presents a float32 file's NaN and Inf voxels as stored, where load_volume counts them and reads
// them as the minimum (or refuses them); it never reads the whole file to find them.
#include <memory>
#include <string>

#include "common/volume/volume_io.h"
#include "common/volume/voxel_source.h"

namespace volpaint {

// Why `path` cannot be opened within the memory budget and must be converted first (a
// gzip-compressed NIfTI whose voxels exceed it: gzip has no random access), or "". Reads the
// header only; throws VolumeError for an unreadable one.
std::string too_big_to_inflate(const std::string& path, const LoadOptions& options = {});

// Throws VolumeError naming the file and the reason; for a .nii.gz whose voxels take more than
// the memory budget (memory_budget.h), that it cannot be read in pieces and how to convert it.
std::unique_ptr<VoxelSource> open_source(const std::string& path, const LoadOptions& options = {});

// open_source behind a BrickCache of the memory budget, except for a volume held in memory
// already, which gets none: its voxels would be held twice.
std::unique_ptr<VoxelSource> open_cached_source(const std::string& path,
                                                const LoadOptions& options = {});

}  // namespace volpaint
