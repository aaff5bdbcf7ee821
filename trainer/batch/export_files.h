#pragma once
// What an export's files are called, and, for the window's export to a base name (a folder and
// a name, as a Save dialog gives them), which of its files exist already (to ask before
// overwriting) and which files of an earlier export to the same base it would leave behind
// (stale: a material since removed, slices since moved), to remove. Only names this export
// itself writes are ever matched, so a user's own files in the folder are never touched.
#include <cstdint>
#include <string>
#include <vector>

#include "trainer/batch/export_source.h"

namespace volpaint {

// Material `m`'s file of an export to `path`: the first material's is `path`, the others carry
// "-<name>" before the extension ("p.nii.gz", "p-scalp.nii.gz").
std::string material_file(const std::string& path, std::size_t m, const std::string& name);

// A slice PNG's name: "<material>_axis<a>_<slice>.png"; and whether a file name has that form.
std::string slice_image_name(const std::string& material, int axis, std::int64_t slice);
bool is_slice_image_name(const std::string& file_name);

// The window's export to `base` (folder/name): base-probability.nii.gz (one per material with
// weights, material_file), base-labels.nii.gz with its two label tables, base-slices/ with the
// given slice images.
struct ExportFiles {
    std::string probability, labels, slices_folder;
    std::vector<std::string> files;  // every file the export writes, in the order it writes them
};
ExportFiles export_files(const std::string& base, const ExportSource& source,
                         const std::vector<std::string>& slice_image_names);

// The base an export to `chosen` (a Save dialog's answer) writes to: the name without its
// extension; a file of an earlier export (its probability, labels or a label table) stands for
// that export's base; trailing '-' are dropped (GTK's chooser completes a typed name to the
// common prefix of the files beside it, "ch2" to "ch2-").
std::string export_base(const std::string& chosen);

// The export's files that exist now.
std::vector<std::string> existing_files(const ExportFiles& files);
// Files of an earlier export to the same base that this one does not write: other materials'
// probabilities (base-probability-*.nii.gz) and slice PNGs (is_slice_image_name) in
// base-slices/. Sorted.
std::vector<std::string> stale_files(const ExportFiles& files);
// Removes stale_files(files); returns how many it removed. Throws std::runtime_error naming a
// file it cannot remove.
std::size_t remove_stale_files(const ExportFiles& files);

}  // namespace volpaint
