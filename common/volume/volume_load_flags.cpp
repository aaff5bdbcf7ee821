#include "common/volume/volume_load_flags.h"

#include <sstream>
#include <stdexcept>

namespace volpaint {

void declare_volume_load_flags(cli::Program& cli, LoadOptions& load) {
    cli::value(cli, "dicom-series", load.dicom_series, "UID",
               "the series to read from a DICOM folder holding several");
    const auto set_spacing = [&load](const std::string& text) {
        load.spacing = parse_spacing(text);
    };
    cli::parsed(cli, "spacing", "X,Y,Z", set_spacing,
                "voxel size in mm of a TIFF stack (which carries none)");
    cli::flag(
        cli, "keep-file-axes", load.keep_file_axes,
        "keep the file's voxel order (default: reorder to the closest RAS order, losslessly)");
    cli::value(cli, "dataset", load.dataset, "PATH",
               "the dataset to read from an HDF5 file holding several (e.g. /exported_data)");
    cli::flag(cli, "allow-outside-data-files", load.allow_outside_data_files,
              "let a NRRD, MetaImage or raw sidecar header read data files outside its own folder");
}

Spacing parse_spacing(const std::string& text) {
    float x = 0, y = 0, z = 0;
    char comma1 = 0, comma2 = 0;
    std::istringstream in(text);
    if (!(in >> x >> comma1 >> y >> comma2 >> z) || comma1 != ',' || comma2 != ',' || !in.eof() ||
        !(x > 0 && y > 0 && z > 0))
        throw std::invalid_argument("--spacing " + text +
                                    ": expected three positive numbers X,Y,Z");
    return {x, y, z};
}

}  // namespace volpaint
