#pragma once
// The command-line flags that steer how a volume is read, the same on every program that loads
// one (the trainer and the renderer): --dicom-series, --spacing, --keep-file-axes,
// --allow-outside-data-files, --memory-budget.
#include <cstdint>
#include <string>

#include "common/base/cli.h"
#include "common/volume/volume_io.h"

namespace volpaint {

// Binds the flags to `load`, which must outlive the parse. A malformed --spacing is refused
// naming the flag.
void declare_volume_load_flags(cli::Program& cli, LoadOptions& load);

// A size in bytes: a whole number, optionally followed by K, M, G or T (powers of 1024, also
// written KB / KiB and so on, any case); throws std::invalid_argument naming the text otherwise.
std::uint64_t parse_memory_size(const std::string& text);

// "X,Y,Z": three positive numbers; throws std::invalid_argument naming the text otherwise.
Spacing parse_spacing(const std::string& text);

}  // namespace volpaint
