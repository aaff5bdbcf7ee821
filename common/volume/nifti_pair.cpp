#include "common/volume/nifti_pair.h"

#include <filesystem>

#include "common/base/volume_error.h"

namespace volpaint {

std::string nifti_pair_partner(const std::string& path, const std::string& from,
                               const std::string& to) {
    std::string base = path;
    std::string gz;
    if (base.ends_with(".gz")) {
        base.resize(base.size() - 3);
        gz = ".gz";
    }
    base.resize(base.size() - from.size());
    const std::string plain = base + to;
    if (std::filesystem::exists(plain + gz)) return plain + gz;
    if (std::filesystem::exists(plain)) return plain;
    if (std::filesystem::exists(plain + ".gz")) return plain + ".gz";
    throw VolumeError(path, "the other half of the .hdr/.img pair (" + plain + ") is missing");
}

bool is_nifti_image_half(const std::string& path) {
    return path.ends_with(".img") || path.ends_with(".img.gz");
}

}  // namespace volpaint
