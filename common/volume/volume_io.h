#pragma once
// Loading and saving volumes. volpaint's own readers: NIfTI-1 (.nii, .nii.gz, .hdr/.img pairs,
// either byte order) and raw voxels described by a JSON sidecar; through ITK (itk_reader.h): DICOM
// series and files, NRRD, MetaImage, Analyze 7.5 and TIFF stacks. Every failure throws VolumeError
// naming the file and reason.
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>

#include "common/volume/volume.h"

namespace volpaint {

// What to do with NaN or Inf voxels. They are always counted (Volume::source.nonfinite_count).
enum class NonFinitePolicy {
    ReplaceWithMinimum,  // default: a NaN reads as the lowest finite value, i.e. as background
    Reject,              // throw VolumeError with the count
};

struct LoadOptions {
    // Refuse volumes whose float32 copy would exceed this many bytes; 0 = half the physical RAM.
    std::uint64_t max_bytes = 0;
    NonFinitePolicy nonfinite = NonFinitePolicy::ReplaceWithMinimum;
    // The series to read from a DICOM folder holding several (its UID as the refusal lists it).
    std::string dicom_series{};
    // The voxel size of a TIFF stack (which carries no slice spacing); refused for other formats.
    std::optional<Spacing> spacing{};
    // Keep the file's voxel order instead of reorienting to the closest RAS order (reorient.h),
    // e.g. to export results on the file's own grid.
    bool keep_file_axes = false;
    // Let a header's data-file reference (NRRD, MetaImage, raw sidecar) leave the header's folder
    // (data_file_reference.h); off, such a header is refused.
    bool allow_outside_data_files = false;
    // The bytes a volume read in pieces may keep in its brick cache (open_source.h); 0 = a quarter
    // of the physical RAM (memory_budget.h).
    std::uint64_t memory_budget = 0;
    // The dataset to read from an HDF5 file holding several (its path, e.g. /exported_data).
    std::string dataset{};
};

// Half of physical memory: the default limit above.
std::uint64_t default_memory_limit();

// Chooses the reader by name: *.nii, *.nii.gz, *.hdr / *.img (pair; Analyze 7.5 when the header
// has no NIfTI magic), *.json (raw sidecar), *.nrrd / *.nhdr, *.mha / *.mhd, *.tif / *.tiff, *.dcm
// or a file with DICOM's "DICM" mark, a folder (a DICOM series, or a TIFF stack when it holds .tif
// files), *.h5 / *.hdf5 / a BigDataViewer *.xml (hdf5_volume.h: level 0, options.dataset), or a
// raw file whose sidecar is "<file>.json". Unless options.keep_file_axes, the voxels
// are then reordered to the closest RAS order (lossless; the matrix follows), so two files of one
// scan give the same grid whatever order their writer chose.
Volume load_volume(const std::string& path, const LoadOptions& options = {});

// A single-file NIfTI (.nii, or its gzip) already in memory; `name` is used in errors.
Volume load_nifti_from_memory(std::span<const std::uint8_t> bytes, const std::string& name,
                              const LoadOptions& options = {});

// The same for a mask: voxels > 0 become 1.
LabelVolume load_mask(const std::string& path, const LoadOptions& options = {});

struct NiftiWriteOptions {
    DataType datatype = DataType::Float32;  // values are rounded and clamped for integer types
    bool big_endian = false;
    bool pair = false;  // write path (.hdr) + .img instead of one .nii
    // Called on the writing thread with the fraction (0..1] of the voxels compressed and written.
    std::function<void(double)> progress = {};
};

// Writes a volume, gzip-compressed when the name ends in .gz (as several gzip members compressed
// in parallel, which every gzip reader takes as one stream), uncompressed otherwise (.nii: the
// fastest; a float probability is only about 10 % larger than its gzip, a label map 50 times);
// spacing and orientation come from the volume (copy them from the source to overlay it in
// ITK-SNAP, FSLeyes or nibabel). A 3-channel volume is written as RGB24.
void write_nifti(const std::string& path, const Volume& volume,
                 const NiftiWriteOptions& options = {});
// A label map as uint8.
void write_nifti(const std::string& path, const LabelVolume& labels,
                 const std::function<void(double)>& progress = {});

// Voxels made as floats a slab of z planes at a time, for volumes never held whole (a 512^3
// probability): `planes(first, last, out)` fills out with planes [first, last) in Volume index
// order. Each slab is written (and, for .gz, compressed as its own gzip members on every core)
// before the next is asked for, so memory stays at one slab and no full-size buffer is zeroed
// and faulted in. Called on the writing thread; it may throw to stop, leaving no file.
struct FloatPlanes {
    Dims dims;
    Spacing spacing;
    Orientation orientation;
    std::function<void(std::int64_t first, std::int64_t last, std::span<float> out)> planes;
    // Stored as this type (integer types rounded and clamped), e.g. uint8 labels.
    DataType datatype = DataType::Float32;
    // A label map: the header says so, as write_nifti of a LabelVolume does.
    bool labels = false;
};
void write_nifti(const std::string& path, const FloatPlanes& source,
                 const std::function<void(double)>& progress = {});

// Raw voxels plus sidecar (format "volpaint-raw/1"): writes `raw_path` and `raw_path + ".json"`.
void write_raw_with_sidecar(const std::string& raw_path, const Volume& volume, DataType datatype,
                            bool big_endian);

}  // namespace volpaint
