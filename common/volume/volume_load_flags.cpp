#include "common/volume/volume_load_flags.h"

#include <sstream>
#include <stdexcept>

namespace volpaint {

void declare_volume_load_flags(CommandLine& cli) {
    cli.option("dicom-series", "UID", "the series to read from a DICOM folder holding several");
    cli.option("spacing", "X,Y,Z", "voxel size in mm of a TIFF stack (which carries none)");
    cli.flag("keep-file-axes",
             "keep the file's voxel order (default: reorder to the closest RAS order, losslessly)");
}

void read_volume_load_flags(const CommandLine& cli, LoadOptions& load) {
    if (cli.has("dicom-series")) load.dicom_series = cli.get("dicom-series");
    if (cli.has("spacing")) load.spacing = parse_spacing(cli.get("spacing"));
    load.keep_file_axes = cli.has("keep-file-axes");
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
