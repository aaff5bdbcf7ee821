#pragma once
// How output files are named from an input or output path: the part before a known extension
// (volumes and meshes), so that "p.nii.gz" gives "p-scalp.nii.gz" and "labels_itksnap.txt".
#include <string>
#include <utility>

namespace volpaint {

// {"out/p", ".nii.gz"} for "out/p.nii.gz"; {path, ""} when the extension is none volpaint
// reads or writes (.nii.gz, .nii, .hdr, .nrrd, .nhdr, .mha, .mhd, .stl, .obj).
std::pair<std::string, std::string> split_extension(const std::string& path);

}  // namespace volpaint
