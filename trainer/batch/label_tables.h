#pragma once
// What each value of an exported label map means, in the files the neighbours' tools read:
// ITK-SNAP's label description file (Segmentation > Import Label Descriptions) and a 3D Slicer
// colour table (.ctbl), each material's name and colour at its label value; 0 is "Clear Label" /
// background.
#include <array>
#include <string>
#include <vector>

namespace volpaint {

// How overlapping materials share the label map, written into both tables as a comment: a
// structure painted inside another (a thalamus inside the brain) is a later material, and keeps
// its voxels, as ITK-SNAP paints a later label over an earlier one.
inline constexpr const char* kLabelOrderRule =
    "where materials overlap (each at p >= 0.5), the one listed later wins";

struct LabelEntry {
    int value = 0;
    std::string name;
    std::array<float, 3> colour{1, 1, 1};  // 0..1
};

std::string itksnap_label_description(const std::vector<LabelEntry>& labels);
std::string slicer_colour_table(const std::vector<LabelEntry>& labels);

// The tables beside `labels_path` (NAME.nii.gz or NAME.nii): NAME_itksnap.txt, NAME_slicer.ctbl.
std::array<std::string, 2> label_table_paths(const std::string& labels_path);
// Writes them (label_table_paths). Returns the two paths written. Throws std::runtime_error naming
// a file it cannot write.
std::array<std::string, 2> write_label_tables(const std::string& labels_path,
                                              const std::vector<LabelEntry>& labels);

}  // namespace volpaint
