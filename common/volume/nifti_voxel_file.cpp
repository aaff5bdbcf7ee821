// Where an uncompressed NIfTI file keeps its voxels (voxel_file_layout.h).
#include <filesystem>

#include "common/base/byte_stream.h"
#include "common/volume/nifti_header.h"
#include "common/volume/nifti_pair.h"
#include "common/volume/nifti_reader.h"
#include "common/volume/voxel_file_layout.h"

namespace volpaint {

bool is_source_type(DataType type) {
    switch (type) {
        case DataType::UInt8:
        case DataType::Int8:
        case DataType::Int16:
        case DataType::UInt16:
        case DataType::Float32:
        case DataType::RGB24:
            return true;
        default:
            return false;
    }
}

namespace {

// The layout of a single file or pair; `gzip`: also where the header or the voxels are
// compressed (offsets then count inflated bytes).
std::optional<VoxelFileLayout> nifti_layout(const std::string& path, bool gzip) {
    if (!gzip && path.ends_with(".gz")) return std::nullopt;
    const bool is_img = is_nifti_image_half(path);
    const std::string header_path = is_img ? nifti_pair_partner(path, ".img", ".hdr") : path;
    ByteStream header = ByteStream::open_file(header_path);
    if (!gzip && header.compressed()) return std::nullopt;
    const auto header_bytes = read_nifti_header_bytes(header);
    if (is_analyze_header(header_bytes)) return std::nullopt;  // ITK's conventions: read whole
    const NiftiHeader h = parse_nifti_header(header_bytes, header_path);
    const DataType type = data_type_from_nifti(h.datatype, header_path);
    const std::string data_file =
        h.single_file ? header_path
                      : (is_img ? path : nifti_pair_partner(header_path, ".hdr", ".img"));
    if (!is_source_type(type) || (!gzip && data_file.ends_with(".gz"))) return std::nullopt;
    return VoxelFileLayout{.name = header_path,
                           .data_file = data_file,
                           .offset = h.single_file ? static_cast<std::uint64_t>(h.vox_offset) : 0,
                           .dims = h.dims(),
                           .type = type,
                           .channels = type == DataType::RGB24 ? 3 : 1,
                           .swapped = h.swapped,
                           .spacing = nifti_spacing(h),
                           .orientation = h.orientation,
                           .map = {h.scl_slope, h.scl_inter}};
}

}  // namespace

std::optional<VoxelFileLayout> nifti_voxel_file(const std::string& path) {
    return nifti_layout(path, false);
}

std::optional<VoxelFileLayout> gzip_nifti_voxel_file(const std::string& path) {
    return nifti_layout(path, true);
}

}  // namespace volpaint
