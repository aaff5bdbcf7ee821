#pragma once
// The formats volpaint reads through ITK's image I/O: DICOM (a series in a folder, or one file,
// multi-frame included, through GDCM), NRRD, MetaImage, Analyze 7.5 and TIFF (a multi-page file
// or a folder of slices). itk_reader.cpp is the only file that includes ITK's headers, so the rest
// of the code and its build time do not depend on them.
//
// Geometry: ITK gives origin, spacing and direction in LPS (DICOM's patient axes); the Volume's
// Orientation holds NIfTI's RAS voxel-to-world matrix, i.e. ITK's with its first two rows negated,
// as sform and qform with code 1 (see common/volume/orientation.h).
#include <string>

#include "common/volume/volume.h"
#include "common/volume/volume_io.h"

namespace volpaint {

enum class ItkFormat { Dicom, Nrrd, MetaImage, Analyze, Tiff };

// `path` is a file, or for Dicom and Tiff a folder (a DICOM series: options.dicom_series picks one
// when it holds several; TIFF: the folder's .tif/.tiff files in name order, one slice each).
// Throws VolumeError naming the file and the reason.
Volume load_with_itk(const std::string& path, ItkFormat format, const LoadOptions& options);

}  // namespace volpaint
