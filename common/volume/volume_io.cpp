#include "common/volume/volume_io.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string_view>

#include "common/base/byte_order.h"
#include "common/base/byte_stream.h"
#include "common/base/regular_file.h"
#include "common/base/volume_error.h"
#include "common/volume/hdf5_source.h"
#include "common/volume/hdf5_volume.h"
#include "common/volume/itk_reader.h"
#include "common/volume/nifti_header.h"
#include "common/volume/nifti_pair.h"
#include "common/volume/nifti_reader.h"
#include "common/volume/raw_sidecar.h"
#include "common/volume/reorient.h"
#include "common/volume/volume_format.h"
#include "common/volume/volume_limits.h"
#include "common/volume/voxel_codec.h"

namespace volpaint {

namespace {

Volume load_nifti(const std::string& path, const LoadOptions& options) {
    const bool is_img = is_nifti_image_half(path);
    const std::string header_path = is_img ? nifti_pair_partner(path, ".img", ".hdr") : path;
    ByteStream header = ByteStream::open_file(header_path);
    const auto header_bytes = read_nifti_header_bytes(header);
    if (is_analyze_header(header_bytes)) return load_with_itk(path, ItkFormat::Analyze, options);
    const NiftiHeader h = parse_nifti_header(header_bytes, header_path);
    if (h.single_file) {
        if (is_img)
            throw VolumeError(header_path,
                              "header says single-file .nii but was paired with " + path);
        return read_nifti_voxels(h, header, header_path, options);
    }
    ByteStream image =
        ByteStream::open_file(is_img ? path : nifti_pair_partner(header_path, ".hdr", ".img"));
    return read_nifti_voxels(h, image, header_path, options);
}

// The `needed` bytes at `offset` of a raw file (inflated if it is gzip), read no further: the
// buffer grows as they arrive, so a file shorter than its sidecar says costs what it holds.
std::vector<std::byte> raw_voxel_bytes(const std::string& path, std::uint64_t offset,
                                       std::uint64_t needed) {
    constexpr std::uint64_t kPiece = std::uint64_t{16} << 20;
    ByteStream in = ByteStream::open_file(path);
    const std::uint64_t skipped = in.skip(offset);
    std::vector<std::byte> bytes;
    bytes.reserve(needed);  // reserved, not yet touched
    while (skipped == offset && bytes.size() < needed) {
        const std::size_t held = bytes.size();
        bytes.resize(std::min(needed, held + kPiece));
        const std::size_t got =
            in.read({reinterpret_cast<std::uint8_t*>(bytes.data()) + held, bytes.size() - held});
        if (held + got < bytes.size()) {
            bytes.resize(held + got);
            break;
        }
    }
    if (bytes.size() < needed)
        throw VolumeError(path, "truncated: sidecar says " + std::to_string(needed) +
                                    " bytes at offset " + std::to_string(offset) +
                                    ", the file holds " + std::to_string(skipped + bytes.size()));
    return bytes;
}

Volume load_raw(const std::string& sidecar_path, const LoadOptions& options) {
    const RawSidecar r = read_raw_sidecar(sidecar_path, options.allow_outside_data_files);
    checked_kept_bytes(r.dims, r.channels, r.type, memory_limit_of(options), sidecar_path);
    const DataType scalar_type = r.type == DataType::RGB24 ? DataType::UInt8 : r.type;
    const std::uint64_t needed = checked_stored_bytes(
        r.dims, r.channels, bytes_per_voxel(scalar_type), memory_limit_of(options), sidecar_path);
    Volume volume = volume_of_bytes(r.dims, r.channels, r.spacing,
                                    scalar_type == DataType::UInt8 ? r.type : scalar_type,
                                    r.big_endian != host_is_big_endian(),
                                    raw_voxel_bytes(r.data_file.string(), r.offset, needed));
    volume.source.path = sidecar_path;
    volume.source.datatype = r.type;
    apply_nonfinite_policy(volume, options.nonfinite == NonFinitePolicy::Reject,
                           r.data_file.string());
    return volume;
}

}  // namespace

Volume load_nifti_from_memory(std::span<const std::uint8_t> bytes, const std::string& name,
                              const LoadOptions& options) {
    ByteStream in = ByteStream::over(bytes, name);
    const NiftiHeader h = parse_nifti_header(read_nifti_header_bytes(in), name);
    if (!h.single_file)
        throw VolumeError(name, "header of a .hdr/.img pair; its voxels are in the .img file");
    return read_nifti_voxels(h, in, name, options);
}

std::uint64_t default_memory_limit() {
    const long pages = ::sysconf(_SC_PHYS_PAGES);
    const long page_size = ::sysconf(_SC_PAGE_SIZE);
    if (pages <= 0 || page_size <= 0) return std::uint64_t{4} << 30;
    return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size) / 2;
}

namespace {

Volume load_in_file_axes(const std::string& path, const LoadOptions& options) {
    // A folder is a DICOM series or a TIFF stack; anything else must be a regular file, not a
    // FIFO that blocks the open or a device that never ends.
    if (!std::filesystem::exists(path)) throw VolumeError(path, "no such file");
    if (!std::filesystem::is_directory(path)) require_regular_file(path);
    if (is_hdf5_path(path)) return load_hdf5_volume(path, options);
    const std::optional<ItkFormat> itk_format = itk_format_of(path);
    if (options.spacing && itk_format != ItkFormat::Tiff)
        throw VolumeError(path,
                          "a spacing was given, but only TIFF stacks take one; this format "
                          "carries its own");
    if (itk_format) return load_with_itk(path, *itk_format, options);
    for (const char* ext : {".nii", ".nii.gz", ".hdr", ".hdr.gz", ".img", ".img.gz"})
        if (path.ends_with(ext)) return load_nifti(path, options);
    return load_raw(sidecar_for(path), options);
}

}  // namespace

Volume load_volume(const std::string& path, const LoadOptions& options) {
    Volume volume = load_in_file_axes(path, options);
    if (!options.keep_file_axes) reorient_to_closest_ras(volume);
    return volume;
}

LabelVolume load_mask(const std::string& path, const LoadOptions& options) {
    return threshold_mask(load_volume(path, options), 0.0f);
}

}  // namespace volpaint
