#include "common/volume/volume_io.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string_view>

#include <nlohmann/json.hpp>

#include "common/base/byte_order.h"
#include "common/base/byte_stream.h"
#include "common/base/file_bytes.h"
#include "common/base/regular_file.h"
#include "common/base/volume_error.h"
#include "common/volume/data_file_reference.h"
#include "common/volume/itk_reader.h"
#include "common/volume/nifti_header.h"
#include "common/volume/nifti_reader.h"
#include "common/volume/reorient.h"
#include "common/volume/volume_limits.h"
#include "common/volume/voxel_codec.h"

namespace volpaint {

namespace {

std::string pair_partner(const std::string& path, const std::string& from, const std::string& to) {
    std::string base = path;
    std::string gz;
    if (base.ends_with(".gz")) {
        base.resize(base.size() - 3);
        gz = ".gz";
    }
    base.resize(base.size() - from.size());
    const std::string plain = base + to;
    if (std::filesystem::exists(plain + gz)) return plain + gz;
    if (std::filesystem::exists(plain)) return plain;
    if (std::filesystem::exists(plain + ".gz")) return plain + ".gz";
    throw VolumeError(path, "the other half of the .hdr/.img pair (" + plain + ") is missing");
}

Volume load_nifti(const std::string& path, const LoadOptions& options) {
    const bool is_img = path.ends_with(".img") || path.ends_with(".img.gz");
    const std::string header_path = is_img ? pair_partner(path, ".img", ".hdr") : path;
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
        ByteStream::open_file(is_img ? path : pair_partner(header_path, ".hdr", ".img"));
    return read_nifti_voxels(h, image, header_path, options);
}

std::string lower_case(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

bool folder_holds_tiff(const std::filesystem::path& folder) {
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        const std::string ext = lower_case(entry.path().extension().string());
        if (ext == ".tif" || ext == ".tiff") return true;
    }
    return false;
}

// DICOM Part 10 files carry "DICM" after a 128-byte preamble, whatever their name.
bool has_dicom_mark(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    char mark[132] = {};
    return in.read(mark, sizeof mark) && std::string_view(mark + 128, 4) == "DICM";
}

// The formats ITK reads for volpaint, by folder, name or DICOM mark; nullopt for volpaint's own.
std::optional<ItkFormat> itk_format_of(const std::string& path) {
    if (std::filesystem::is_directory(path))
        return folder_holds_tiff(path) ? ItkFormat::Tiff : ItkFormat::Dicom;
    const std::string name = lower_case(path);
    for (const char* ext : {".nrrd", ".nhdr"})
        if (name.ends_with(ext)) return ItkFormat::Nrrd;
    for (const char* ext : {".mha", ".mhd"})
        if (name.ends_with(ext)) return ItkFormat::MetaImage;
    for (const char* ext : {".tif", ".tiff"})
        if (name.ends_with(ext)) return ItkFormat::Tiff;
    if (name.ends_with(".dcm") || has_dicom_mark(path)) return ItkFormat::Dicom;
    return std::nullopt;
}

std::string sidecar_for(const std::string& path) {
    if (path.ends_with(".json")) return path;
    if (std::filesystem::exists(path + ".json")) return path + ".json";
    throw VolumeError(path,
                      "unknown volume format (expected .nii, .nii.gz, .hdr/.img, .nrrd, .nhdr, "
                      ".mha, .mhd, .tif, .tiff, .dcm, a DICOM or TIFF folder, or a raw file with "
                      "a JSON sidecar named <file>.json)");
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
    const auto text = read_file_bytes(sidecar_path, 1 << 20);
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text.begin(), text.end());
    } catch (const nlohmann::json::exception& e) {
        throw VolumeError(sidecar_path, std::string("sidecar is not valid JSON: ") + e.what());
    }
    try {
        if (j.value("format", "") != "volpaint-raw/1")
            throw VolumeError(sidecar_path, "sidecar format must be \"volpaint-raw/1\"");
        const auto dims = j.at("dims").get<std::vector<std::int64_t>>();
        if (dims.size() != 3) throw VolumeError(sidecar_path, "dims must have 3 entries");
        const DataType type = data_type_from_string(j.at("datatype").get<std::string>());
        const std::string endian = j.value("endianness", "little");
        if (endian != "little" && endian != "big")
            throw VolumeError(sidecar_path, "endianness must be \"little\" or \"big\"");
        const int channels = j.value("channels", type == DataType::RGB24 ? 3 : 1);
        if (channels != 1 && channels != 3)
            throw VolumeError(sidecar_path, "channels must be 1 or 3");
        if (type == DataType::RGB24 && channels != 3)
            throw VolumeError(sidecar_path, "rgb24 data has 3 channels");
        const auto spacing = j.value("spacing", std::vector<float>{1, 1, 1});
        if (spacing.size() != 3 || !(spacing[0] > 0 && spacing[1] > 0 && spacing[2] > 0))
            throw VolumeError(sidecar_path, "spacing must be 3 positive numbers");
        const std::uint64_t offset = j.value("offset", std::uint64_t{0});
        const std::filesystem::path raw = resolve_data_file(
            sidecar_path, j.at("file").get<std::string>(), options.allow_outside_data_files);

        const Dims d{dims[0], dims[1], dims[2]};
        checked_kept_bytes(d, channels, type, memory_limit_of(options), sidecar_path);
        const std::size_t scalar_bytes = type == DataType::RGB24 ? 1 : bytes_per_voxel(type);
        const DataType scalar_type = type == DataType::RGB24 ? DataType::UInt8 : type;
        const std::uint64_t needed =
            checked_stored_bytes(d, channels, scalar_bytes, memory_limit_of(options), sidecar_path);
        const bool swapped = (endian == "big") != host_is_big_endian();
        Volume volume = volume_of_bytes(d, channels, {spacing[0], spacing[1], spacing[2]},
                                        scalar_type == DataType::UInt8 ? type : scalar_type,
                                        swapped, raw_voxel_bytes(raw.string(), offset, needed));
        volume.source.path = sidecar_path;
        volume.source.datatype = type;
        apply_nonfinite_policy(volume, options.nonfinite == NonFinitePolicy::Reject, raw.string());
        return volume;
    } catch (const nlohmann::json::exception& e) {
        throw VolumeError(sidecar_path, std::string("bad sidecar field: ") + e.what());
    } catch (const std::invalid_argument& e) {
        throw VolumeError(sidecar_path, e.what());
    }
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
