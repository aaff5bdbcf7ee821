#pragma once
// The other half of a NIfTI / Analyze .hdr/.img pair, plain or gzip.
#include <string>

namespace volpaint {

// The file beside `path` (which ends in `from`, optionally followed by .gz) that ends in `to`:
// with path's .gz when that exists, else plain, else gzip. Throws VolumeError naming `path` when
// neither exists.
std::string nifti_pair_partner(const std::string& path, const std::string& from,
                               const std::string& to);

// A path naming the pair's image half (.img or .img.gz) rather than its header.
bool is_nifti_image_half(const std::string& path);

}  // namespace volpaint
