#pragma once
// The data files a NRRD header names in its "data file:" field: one file, a LIST of names
// following the field, or a numbered pattern "FORMAT MIN MAX STEP [SUBDIM]". Each must lie in
// the header's folder (data_file_reference.h) and be a regular file, checked before Teem, ITK's
// NRRD reader, opens any of them.
#include <string>
#include <string_view>
#include <vector>

namespace volpaint {

// The names as the header gives them, in order; empty when the data is in the header's own file.
// Throws VolumeError naming `name` for a pattern that is not one integer conversion, a zero step
// or more than kMaxDataFiles files.
std::vector<std::string> nrrd_data_file_names(std::string_view header, const std::string& name);

// Reads the header at `path` and checks every data file it names; throws VolumeError naming the
// header, the slice and the reference.
void check_nrrd_data_files(const std::string& path, bool allow_outside_data_files);

}  // namespace volpaint
