// Where an uncompressed NRRD or MetaImage file keeps its voxels (voxel_file_layout.h): the grid,
// geometry and byte order as ITK reads them from the header, the data's place by volpaint's own
// header parsers (nrrd_header.h, metaimage_data.h), and the sizes by the checks load_volume makes.
#include <filesystem>
#include <fstream>
#include <vector>

#include "common/base/byte_order.h"
#include "common/base/volume_error.h"
#include "common/volume/data_file_reference.h"
#include "common/volume/header_words.h"
#include "common/volume/itk_reader.h"
#include "common/volume/metaimage_data.h"
#include "common/volume/metaimage_files.h"
#include "common/volume/nrrd_header.h"
#include "common/volume/voxel_file_layout.h"
#include "common/volume/voxel_source.h"

namespace volpaint {

namespace {

namespace fs = std::filesystem;

// The layout of `h`'s voxels in `data_file` from `offset`; nullopt for a type no source presents.
std::optional<VoxelFileLayout> layout_of(const std::string& path, const ItkHeader& h,
                                         const std::string& data_file, std::uint64_t offset) {
    if (!h.type || !is_source_type(*h.type)) return std::nullopt;
    if ((h.channels == 3) != (*h.type == DataType::RGB24)) return std::nullopt;
    return VoxelFileLayout{.name = path,
                           .data_file = data_file,
                           .offset = offset,
                           .dims = h.dims,
                           .type = *h.type,
                           .channels = h.channels,
                           .swapped = h.big_endian != host_is_big_endian(),
                           .spacing = spacing_of(h.affine),
                           .orientation = orientation_from_affine(h.affine),
                           .map = {}};
}

std::uint64_t stored_bytes(const ItkHeader& h) {
    return static_cast<std::uint64_t>(h.dims.count()) * static_cast<std::uint64_t>(h.channels) *
           (*h.type == DataType::RGB24 ? 1 : bytes_per_voxel(*h.type));
}

std::vector<std::uint8_t> nrrd_head(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::vector<std::uint8_t> head(kNrrdHeaderProbeBytes);
    in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    return head;
}

}  // namespace

std::optional<VoxelFileLayout> metaimage_voxel_file(const std::string& path,
                                                    bool allow_outside_data_files) {
    const ItkHeader h = read_itk_header(path, ItkFormat::MetaImage,
                                        {.allow_outside_data_files = allow_outside_data_files});
    if (!h.binary || h.compressed || !h.type) return std::nullopt;
    const std::vector<std::int64_t> dims{h.dims.x, h.dims.y, h.dims.z};
    const MetaImageData data = parse_metaimage_data(header_prefix(path, 16 << 20), dims, path);
    if (data.kind != MetaImageData::Kind::Local && data.kind != MetaImageData::Kind::File)
        return std::nullopt;
    check_metaimage_files(
        path,
        {.dims = dims,
         .voxel_bytes = stored_bytes(h) / static_cast<std::uint64_t>(h.dims.count()),
         .binary = true,
         .header_size = h.header_size},
        allow_outside_data_files);
    if (data.kind == MetaImageData::Kind::Local) return layout_of(path, h, path, data.data_offset);
    const fs::path file = resolve_data_file(path, data.files.front(), allow_outside_data_files);
    const std::uint64_t bytes = stored_bytes(h);
    const std::uint64_t held = fs::file_size(file);
    const std::uint64_t offset = h.header_size == -1 ? held - bytes
                                 : h.header_size > 0 ? std::uint64_t(h.header_size)
                                                     : 0;
    return layout_of(path, h, file.string(), offset);
}

std::optional<VoxelFileLayout> nrrd_voxel_file(const std::string& path,
                                               bool allow_outside_data_files) {
    const NrrdLayout nrrd = parse_nrrd_layout(nrrd_head(path), path);
    if (nrrd.encoding != "raw" || nrrd.several_files) return std::nullopt;
    const ItkHeader h = read_itk_header(path, ItkFormat::Nrrd,
                                        {.allow_outside_data_files = allow_outside_data_files});
    if (!h.type) return std::nullopt;
    const std::string data =
        nrrd.data_file.empty()
            ? path
            : resolve_data_file(path, nrrd.data_file, allow_outside_data_files).string();
    const std::uint64_t bytes = stored_bytes(h);
    const std::uint64_t held = fs::file_size(data);
    if (const auto why = nrrd_shortfall(nrrd, bytes, element_bytes(*h.type), held))
        throw VolumeError(data, *why);
    const std::uint64_t start = nrrd.data_file.empty() ? nrrd.header_bytes : 0;
    const std::uint64_t offset =
        nrrd.byte_skip == -1 ? held - bytes : start + std::uint64_t(nrrd.byte_skip);
    return layout_of(path, h, data, offset);
}

}  // namespace volpaint
