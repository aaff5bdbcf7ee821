#include "common/volume/open_source.h"

#include <filesystem>
#include <optional>

#include "common/base/byte_stream.h"
#include "common/base/regular_file.h"
#include "common/base/volume_error.h"
#include "common/volume/brick_cache.h"
#include "common/volume/file_voxel_source.h"
#include "common/volume/hdf5_source.h"
#include "common/volume/in_memory_source.h"
#include "common/volume/memory_budget.h"
#include "common/volume/nifti_header.h"
#include "common/volume/nifti_pair.h"
#include "common/volume/nifti_reader.h"
#include "common/volume/raw_sidecar.h"
#include "common/volume/tiff_stack_source.h"
#include "common/volume/volume_format.h"
#include "common/volume/voxel_file_layout.h"

namespace volpaint {

// A gzip NIfTI is inflated from its start to reach any voxel: above the budget it is refused,
// naming the conversion to a format read in pieces, rather than held whole.
std::string too_big_to_inflate(const std::string& path, const LoadOptions& options) {
    const bool gzip_nifti =
        path.ends_with(".nii.gz") || path.ends_with(".hdr.gz") || path.ends_with(".img.gz");
    if (!gzip_nifti) return "";
    const std::string header_path =
        is_nifti_image_half(path) ? nifti_pair_partner(path, ".img", ".hdr") : path;
    ByteStream in = ByteStream::open_file(header_path);
    const NiftiHeader h = parse_nifti_header(read_nifti_header_bytes(in), header_path);
    const std::uint64_t stored = static_cast<std::uint64_t>(h.dims().count()) *
                                 bytes_per_voxel(data_type_from_nifti(h.datatype, header_path));
    const std::uint64_t budget = memory_budget_of(options);
    if (stored <= budget) return "";
    return "a gzip-compressed NIfTI cannot be read in pieces, and its " +
           std::to_string(stored >> 20) + " MiB of voxels exceed the memory budget of " +
           std::to_string(budget >> 20) + " MiB";
}

namespace {

bool is_nifti(const std::string& name) {
    for (const char* ext : {".nii", ".nii.gz", ".hdr", ".hdr.gz", ".img", ".img.gz"})
        if (name.ends_with(ext)) return true;
    return false;
}

void check_gzip_nifti_fits(const std::string& path, const LoadOptions& options) {
    if (const std::string why = too_big_to_inflate(path, options); !why.empty())
        throw VolumeError(path, why + "; convert it once with volpaint-trainer --convert-to-bdv " +
                                    path + " (or raise --memory-budget)");
}

// Where an uncompressed file of the given format keeps its voxels; nullopt when it cannot be read
// in place.
std::optional<VoxelFileLayout> voxel_file_of(const std::string& path,
                                             const std::optional<ItkFormat>& itk,
                                             const LoadOptions& options) {
    const bool allow = options.allow_outside_data_files;
    if (itk == ItkFormat::Nrrd) return nrrd_voxel_file(path, allow);
    if (itk == ItkFormat::MetaImage) return metaimage_voxel_file(path, allow);
    if (itk) return std::nullopt;
    if (is_nifti(path)) return nifti_voxel_file(path);
    return raw_voxel_file(sidecar_for(path), allow);
}

std::unique_ptr<VoxelSource> in_memory(const std::string& path, const LoadOptions& options) {
    return std::make_unique<InMemorySource>(
        std::make_shared<const Volume>(load_volume(path, options)));
}

// Mapped where the voxels fit the memory budget: warm reads are 8.5 times pread's. A file
// larger than the budget is read with pread: its mapped pages would count as this process's
// memory (16.8 GB resident converting a 16 GiB file), and cold, which such a file mostly is, the
// two read alike (463 against 421 MiB/s).
FileAccess file_access_for(const VoxelFileLayout& file, const LoadOptions& options) {
    const std::uint64_t bytes =
        std::uint64_t(file.dims.count()) * std::uint64_t(file.channels) * element_bytes(file.type);
    return bytes > memory_budget_of(options) ? FileAccess::Pread : FileAccess::Mapped;
}

}  // namespace

std::unique_ptr<VoxelSource> open_source(const std::string& path, const LoadOptions& options) {
    if (!std::filesystem::exists(path)) throw VolumeError(path, "no such file");
    if (!std::filesystem::is_directory(path)) require_regular_file(path);
    // HDF5 and BigDataViewer (.h5, .hdf5, a BigDataViewer .xml), before the formats below: read
    // chunk by chunk, a spacing given replacing the file's.
    if (is_hdf5_path(path)) return open_hdf5_source(path, options.dataset, options);
    const std::optional<ItkFormat> itk = itk_format_of(path);
    if (options.spacing && itk != ItkFormat::Tiff)
        throw VolumeError(path,
                          "a spacing was given, but only TIFF stacks take one; this format "
                          "carries its own");
    if (itk == ItkFormat::Tiff) {
        if (tiff_stack_readable(path))
            return std::make_unique<TiffStackSource>(path, options.spacing);
        return in_memory(path, options);
    }
    if (!itk && is_nifti(path) && path.ends_with(".gz")) check_gzip_nifti_fits(path, options);
    if (const auto file = voxel_file_of(path, itk, options))
        return std::make_unique<FileVoxelSource>(*file, options.keep_file_axes,
                                                 file_access_for(*file, options));
    return in_memory(path, options);
}

std::unique_ptr<VoxelSource> open_cached_source(const std::string& path,
                                                const LoadOptions& options) {
    std::unique_ptr<VoxelSource> source = open_source(path, options);
    if (dynamic_cast<const InMemorySource*>(source.get())) return source;
    return std::make_unique<BrickCache>(std::shared_ptr<const VoxelSource>(std::move(source)),
                                        memory_budget_of(options));
}

}  // namespace volpaint
