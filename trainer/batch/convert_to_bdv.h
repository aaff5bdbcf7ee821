#pragma once
// --convert-to-bdv: any volume volpaint reads, as BigDataViewer's XML + HDF5 pyramid
// (common/volume/bdv_writer.h), with progress. An HDF5 input is read box by box; any other file
// (a .nii.gz, which cannot be read in pieces) is loaded whole first.
#include <string>

#include "common/volume/volume_io.h"

namespace volpaint {

// The output beside IN when none is given: IN without its extensions (.nii.gz, .h5) + ".xml".
std::string default_bdv_output(const std::string& input);

// Writes `output` (or the default) and prints what it wrote; a run cut off is continued by the
// next one (write_bdv's resume). Throws VolumeError naming the file and the reason.
void convert_to_bdv(const std::string& input, const std::string& output, const LoadOptions& load);

}  // namespace volpaint
