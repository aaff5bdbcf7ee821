#include "common/volume/volume_load_flags.h"

#include <algorithm>
#include <cctype>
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
    cli::flag(cli, "allow-outside-data-files", load.allow_outside_data_files,
              "let a NRRD, MetaImage or raw sidecar header read data files outside its own folder");
    const auto set_budget = [&load](const std::string& text) {
        load.memory_budget = parse_memory_size(text);
    };
    cli::parsed(cli, "memory-budget", "SIZE", set_budget,
                "memory for the bricks of a volume read in pieces, e.g. 512M, 2G (default: a "
                "quarter of the physical memory)");
}

std::uint64_t parse_memory_size(const std::string& text) {
    const auto refuse = [&] {
        return std::invalid_argument("--memory-budget " + text +
                                     ": expected a size such as 512M, 2G, 64MiB or bytes");
    };
    std::size_t digits = 0;
    while (digits < text.size() && std::isdigit(static_cast<unsigned char>(text[digits]))) ++digits;
    if (digits == 0 || digits > 15) throw refuse();
    std::string unit = text.substr(digits);
    std::transform(unit.begin(), unit.end(), unit.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    int shift = -1;
    const char* const prefixes[] = {"", "K", "M", "G", "T"};
    for (int i = 0; i < 5; ++i)
        for (const char* tail : {"", "B", "IB"})
            if (unit == (std::string(prefixes[i]) + tail) && !(i == 0 && *tail == 'I'))
                shift = 10 * i;
    const std::uint64_t count = std::stoull(text.substr(0, digits));
    if (shift < 0 || count == 0 || (shift > 0 && count > (~std::uint64_t{0} >> shift)))
        throw refuse();
    return count << shift;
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
