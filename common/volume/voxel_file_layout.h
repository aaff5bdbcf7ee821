#pragma once
// Where a file keeps its voxels uncompressed, and the grid they lie on in the file's own axes:
// what a file source (file_voxel_source.h) needs to read any box straight from the file. One
// function per format reads it from the format's header, with that format's own parser and
// checks; each gives nullopt where the voxels cannot be read in place (compressed, several data
// files, ASCII, a stored type the sources do not present), and load_volume reads those whole.
#include <cstdint>
#include <optional>
#include <string>

#include "common/volume/value_map.h"
#include "common/volume/volume.h"

namespace volpaint {

struct VoxelFileLayout {
    std::string name;       // the file opened (the header): how errors name the source
    std::string data_file;  // the file holding the voxels (the same for one-file formats)
    std::uint64_t offset = 0;
    Dims dims;
    DataType type = DataType::UInt8;  // uint8, int8, int16, uint16, float32 or rgb24
    int channels = 1;
    bool swapped = false;  // stored in the other byte order than this machine's
    Spacing spacing;
    Orientation orientation;  // as load_volume has it before reordering to RAS
    ValueMap map;
};

// The types a VoxelSource presents (voxel_source.h).
bool is_source_type(DataType type);

// .nii (uncompressed), or a .hdr/.img pair whose image half is uncompressed.
std::optional<VoxelFileLayout> nifti_voxel_file(const std::string& path);
// The same, compressed or not: data_file may be gzip, the offset then counting inflated bytes
// (what a streamed reader, streamed_nifti_source.h, skips).
std::optional<VoxelFileLayout> gzip_nifti_voxel_file(const std::string& path);
// A raw file and its JSON sidecar (raw_sidecar.h).
std::optional<VoxelFileLayout> raw_voxel_file(const std::string& sidecar_path,
                                              bool allow_outside_data_files);
// .mha / .mhd with binary, uncompressed voxels in one file; geometry as ITK reads it.
std::optional<VoxelFileLayout> metaimage_voxel_file(const std::string& path,
                                                    bool allow_outside_data_files);
// .nrrd / .nhdr in raw encoding, in one file; geometry as ITK reads it.
std::optional<VoxelFileLayout> nrrd_voxel_file(const std::string& path,
                                               bool allow_outside_data_files);

}  // namespace volpaint
