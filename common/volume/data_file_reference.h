#pragma once
// Where a header's reference to its voxel data (NRRD "data file:", MetaImage "ElementDataFile",
// a raw sidecar's "file") may point. A header received from elsewhere must not pull /etc/passwd
// or a neighbour's scan into the volume the trainer serves and exports: the data file must lie in
// the header's folder or below it, symbolic links resolved, unless the user allowed more
// (LoadOptions::allow_outside_data_files, the --allow-outside-data-files flag).
#include <cstdint>
#include <filesystem>
#include <string>

namespace volpaint {

// The data file `reference` names, relative to the header's folder unless absolute. Throws
// VolumeError naming the header and the reference when it resolves outside that folder and
// `allow_outside` is false, or when it is missing or not a regular file (a FIFO, a device, a
// folder). `role` is what the messages call it ("slice 3's data file").
std::filesystem::path resolve_data_file(const std::string& header_path,
                                        const std::string& reference, bool allow_outside,
                                        const std::string& role = "its data file");

// The same check without the regular-file test, for a data file that may be missing (a MetaImage
// data file that MetaIO also looks for with .gz appended).
std::filesystem::path confined_data_file(const std::string& header_path,
                                         const std::string& reference, bool allow_outside,
                                         const std::string& role = "its data file");

// More data files than this is no stack of slices but a header meant to keep the reader busy.
constexpr std::int64_t kMaxDataFiles = std::int64_t{1} << 16;

// The name a numbered pattern (MetaImage's and NRRD's "slice%03d.raw MIN MAX STEP") gives file
// `index`. The pattern must hold exactly one integer conversion (both readers hand it to
// sprintf); else VolumeError naming `header_path`.
std::string numbered_name(const std::string& pattern, std::int64_t index,
                          const std::string& header_path);

}  // namespace volpaint
