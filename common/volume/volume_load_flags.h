#pragma once
// The command-line flags that steer how a volume is read, the same on every program that loads
// one (the trainer and the renderer): --dicom-series, --spacing, --keep-file-axes,
// --allow-outside-data-files, --dataset.
#include <string>

#include "common/base/cli.h"
#include "common/volume/volume_io.h"

namespace volpaint {

// Binds the flags to `load`, which must outlive the parse. A malformed --spacing is refused
// naming the flag.
void declare_volume_load_flags(cli::Program& cli, LoadOptions& load);

// "X,Y,Z": three positive numbers; throws std::invalid_argument naming the text otherwise.
Spacing parse_spacing(const std::string& text);

}  // namespace volpaint
