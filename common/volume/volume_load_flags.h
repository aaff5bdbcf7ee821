#pragma once
// The command-line flags that steer how a volume is read, the same on every program that loads
// one (the trainer and the renderer): --dicom-series, --spacing, --keep-file-axes.
#include <string>

#include "common/base/command_line.h"
#include "common/volume/volume_io.h"

namespace volpaint {

void declare_volume_load_flags(CommandLine& cli);
// Sets those of `load` the flags name. Throws std::invalid_argument for a malformed --spacing.
void read_volume_load_flags(const CommandLine& cli, LoadOptions& load);

// "X,Y,Z": three positive numbers; throws std::invalid_argument naming the text otherwise.
Spacing parse_spacing(const std::string& text);

}  // namespace volpaint
