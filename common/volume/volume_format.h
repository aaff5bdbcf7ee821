#pragma once
// Which reader a path goes to: the formats ITK reads for volpaint, told by folder, name or DICOM
// mark. load_volume and open_source both decide by it, so a file opened in pieces and the same
// file loaded whole are read as the same format.
#include <optional>
#include <string>

#include "common/volume/itk_reader.h"

namespace volpaint {

// Nullopt for volpaint's own formats (NIfTI, raw + JSON sidecar).
std::optional<ItkFormat> itk_format_of(const std::string& path);

std::string lower_case(std::string text);

}  // namespace volpaint
