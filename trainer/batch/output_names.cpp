#include "trainer/batch/output_names.h"

namespace volpaint {

std::pair<std::string, std::string> split_extension(const std::string& path) {
    for (const char* ext :
         {".nii.gz", ".nii", ".hdr", ".nrrd", ".nhdr", ".mha", ".mhd", ".stl", ".obj"}) {
        const std::string e = ext;
        if (path.ends_with(e)) return {path.substr(0, path.size() - e.size()), e};
    }
    return {path, ""};
}

}  // namespace volpaint
