#pragma once
// --convert-to-bdv: any volume volpaint reads, as BigDataViewer's XML + HDF5 pyramid
// (common/volume/bdv_writer.h), with progress. The input is opened with open_source under the
// memory budget: read in pieces where its format allows (uncompressed files in place, TIFF
// pages, HDF5 chunks); a .nii.gz whose voxels fit the budget is loaded whole, a larger one
// inflated front to back into the writer a slab of planes at a time (streamed_nifti_source.h);
// other formats are loaded whole. 8- and 16-bit voxels are written as stored; other values as
// 16-bit integers, exactly where they are integers, else quantised.
#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/volume/volume_io.h"

namespace volpaint {

// The output beside IN when none is given: IN without its extensions (.nii.gz, .h5) + ".xml".
std::string default_bdv_output(const std::string& input);

// `step` ("BigDataViewer pyramid", or the pass finding a float volume's range) is done to
// `fraction`. It may throw to stop the conversion (the partial file is kept for the next run).
using ConvertProgress = std::function<void(const std::string& step, double fraction)>;

// Thrown when the stop flag was raised: the partial file is kept, the next run continues it.
struct ConversionStopped : std::runtime_error {
    ConversionStopped() : std::runtime_error("conversion stopped") {}
};

struct BdvConversion {
    std::string output;              // the XML written (its .h5 beside it)
    std::string summary;             // "wrote OUT: 1024x1024x1024, 5 levels, the top 64x64x64"
    std::vector<std::string> notes;  // e.g. how non-integer values were quantised
    bool streamed = false;           // a .nii.gz inflated front to back rather than loaded whole
};

// The form a window runs as a background job: progress on the calling thread, `stop` looked at
// after every chunk (ConversionStopped). A run cut off is continued by the next one
// (write_bdv's resume; a streamed .nii.gz is inflated again up to where it stopped, not
// rewritten). Throws VolumeError naming the file and the reason.
BdvConversion convert_to_bdv(const std::string& input, const std::string& output,
                             const LoadOptions& load, const ConvertProgress& progress,
                             const std::atomic<bool>* stop = nullptr);

// The command line's: writes `output` (or the default), printing progress and what it wrote.
void convert_to_bdv(const std::string& input, const std::string& output, const LoadOptions& load);

}  // namespace volpaint
