#pragma once
// --convert-to-bdv: any volume volpaint reads, as BigDataViewer's XML + HDF5 pyramid
// (common/volume/bdv_writer.h), with progress. The input is opened with open_source: read in
// pieces where its format allows (uncompressed files in place, TIFF pages, HDF5 chunks), loaded
// whole otherwise (a .nii.gz, whatever the memory budget). 8- and 16-bit voxels are written as
// stored; other values as 16-bit integers, exactly where they are integers, else quantised.
#include <string>

#include "common/volume/volume_io.h"

namespace volpaint {

// The output beside IN when none is given: IN without its extensions (.nii.gz, .h5) + ".xml".
std::string default_bdv_output(const std::string& input);

// Writes `output` (or the default) and prints what it wrote; a run cut off is continued by the
// next one (write_bdv's resume). Throws VolumeError naming the file and the reason.
void convert_to_bdv(const std::string& input, const std::string& output, const LoadOptions& load);

}  // namespace volpaint
