#pragma once
// The JSON sidecar ("volpaint-raw/1") that describes a file of raw voxels: its grid, stored type,
// byte order, spacing and where in which file the voxels start. Read by the raw reader and by
// the source that maps the raw file in pieces.
#include <cstdint>
#include <filesystem>
#include <string>

#include "common/volume/volume.h"

namespace volpaint {

struct RawSidecar {
    Dims dims;
    DataType type = DataType::UInt8;
    int channels = 1;  // 3 for rgb24
    bool big_endian = false;
    Spacing spacing;
    std::uint64_t offset = 0;  // of the first voxel in `data_file`
    std::filesystem::path data_file;
};

// Parses and checks the sidecar (its "file" resolved by data_file_reference.h's rules). Throws
// VolumeError naming the sidecar and the field at fault.
RawSidecar read_raw_sidecar(const std::string& sidecar_path, bool allow_outside_data_files);

// The sidecar of `path`: itself when it ends in .json, else "<path>.json" when that exists;
// otherwise throws VolumeError naming `path` as of an unknown format.
std::string sidecar_for(const std::string& path);

}  // namespace volpaint
