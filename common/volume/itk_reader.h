#pragma once
// The formats volpaint reads through ITK's image I/O: DICOM (a series in a folder, or one file,
// multi-frame included, through GDCM), NRRD, MetaImage, Analyze 7.5 and TIFF (a multi-page file
// or a folder of slices). itk_reader.cpp is the only file that includes ITK's headers, so the rest
// of the code and its build time do not depend on them.
//
// Geometry: ITK gives origin, spacing and direction in LPS (DICOM's patient axes); the Volume's
// Orientation holds NIfTI's RAS voxel-to-world matrix, i.e. ITK's with its first two rows negated,
// as sform and qform with code 1 (see common/volume/orientation.h).
#include <cstdint>
#include <optional>
#include <string>

#include "common/volume/orientation.h"
#include "common/volume/volume.h"
#include "common/volume/volume_io.h"

namespace volpaint {

enum class ItkFormat { Dicom, Nrrd, MetaImage, Analyze, Tiff };

// `path` is a file, or for Dicom and Tiff a folder (a DICOM series: options.dicom_series picks one
// when it holds several; TIFF: the folder's .tif/.tiff files in name order, one slice each).
// Throws VolumeError naming the file and the reason.
Volume load_with_itk(const std::string& path, ItkFormat format, const LoadOptions& options);

// What ITK reads from one file's header alone (no voxel is read): the grid and geometry a
// load_with_itk of that file gives before reordering, and how the voxels are stored. For the
// sources that read NRRD and MetaImage files in pieces.
struct ItkHeader {
    Dims dims;
    int channels = 1;
    std::optional<DataType> type;  // none for 64-bit integers
    bool big_endian = false;
    Affine affine{};  // RAS voxel-to-world, as load_with_itk stores it
    // MetaImage only: BinaryData, CompressedData, HeaderSize (-1: the voxels end the file).
    bool binary = true, compressed = false;
    std::int64_t header_size = 0;
};
// Nrrd or MetaImage; a NRRD's data files are checked (nrrd_data_files.h) before ITK opens them.
// Throws VolumeError naming the file.
ItkHeader read_itk_header(const std::string& path, ItkFormat format, const LoadOptions& options);

}  // namespace volpaint
