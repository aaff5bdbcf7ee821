#include "trainer/batch/export_files.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string_view>

#include "trainer/batch/label_tables.h"
#include "trainer/batch/output_names.h"

namespace volpaint {

namespace fs = std::filesystem;

std::string material_file(const std::string& path, std::size_t m, const std::string& name) {
    if (m == 0) return path;
    const auto [stem, ext] = split_extension(path);
    return stem + "-" + name + ext;
}

std::string slice_image_name(const std::string& material, int axis, std::int64_t slice) {
    return material + "_axis" + std::to_string(axis) + "_" + std::to_string(slice) + ".png";
}

bool is_slice_image_name(const std::string& file_name) {
    if (!file_name.ends_with(".png")) return false;
    const std::string body = file_name.substr(0, file_name.size() - 4);
    const std::size_t at = body.rfind("_axis");
    if (at == std::string::npos || at == 0) return false;
    const std::string rest = body.substr(at + 5);  // "<a>_<slice>"
    if (rest.size() < 3 || rest[0] < '0' || rest[0] > '2' || rest[1] != '_') return false;
    return std::all_of(rest.begin() + 2, rest.end(),
                       [](unsigned char c) { return std::isdigit(c) != 0; });
}

ExportFiles export_files(const std::string& base, const ExportSource& source,
                         const std::vector<std::string>& slice_image_names) {
    ExportFiles f{.probability = base + "-probability.nii.gz",
                  .labels = base + "-labels.nii.gz",
                  .slices_folder = base + "-slices",
                  .files = {}};
    for (const std::string& name : slice_image_names)
        f.files.push_back((fs::path(f.slices_folder) / name).string());
    for (std::size_t m = 0; m < source.materials.size(); ++m)
        if (source.materials[m].weights)
            f.files.push_back(material_file(f.probability, m, source.materials[m].style.name));
    f.files.push_back(f.labels);
    for (const std::string& table : label_table_paths(f.labels)) f.files.push_back(table);
    return f;
}

std::string export_base(const std::string& chosen) {
    std::string base = split_extension(chosen).first;
    for (const char* ext : {".txt", ".ctbl"})
        if (base.ends_with(ext)) base.resize(base.size() - std::string_view(ext).size());
    for (const char* suffix : {"-probability", "-labels", "-labels_itksnap", "-labels_slicer"})
        if (base.ends_with(suffix)) {
            base.resize(base.size() - std::string_view(suffix).size());
            break;
        }
    while (base.ends_with('-')) base.pop_back();
    return base;
}

std::vector<std::string> existing_files(const ExportFiles& files) {
    std::vector<std::string> out;
    for (const std::string& f : files.files)
        if (fs::exists(f)) out.push_back(f);
    return out;
}

namespace {

// The regular files directly in `folder` whose names `ours` accepts; none when it is missing.
template <class Ours>
std::vector<std::string> files_named(const fs::path& folder, Ours ours) {
    std::vector<std::string> out;
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(folder, error))
        if (entry.is_regular_file() && ours(entry.path().filename().string()))
            out.push_back(entry.path().string());
    return out;
}

}  // namespace

std::vector<std::string> stale_files(const ExportFiles& files) {
    const std::set<std::string> written(files.files.begin(), files.files.end());
    const fs::path probability(files.probability);
    const std::string prefix = split_extension(probability.filename().string()).first + "-";
    auto candidates =
        files_named(probability.parent_path().empty() ? "." : probability.parent_path(),
                    [&](const std::string& name) {
                        return name.size() > prefix.size() + 7 && name.starts_with(prefix) &&
                               name.ends_with(".nii.gz");
                    });
    for (std::string& c : candidates)  // as export_files names them: relative when base is
        if (probability.parent_path().empty()) c = fs::path(c).filename().string();
    const auto slices = files_named(files.slices_folder, is_slice_image_name);
    candidates.insert(candidates.end(), slices.begin(), slices.end());
    std::vector<std::string> stale;
    for (const std::string& c : candidates)
        if (!written.contains(c)) stale.push_back(c);
    std::sort(stale.begin(), stale.end());
    return stale;
}

std::size_t remove_stale_files(const ExportFiles& files) {
    const auto stale = stale_files(files);
    for (const std::string& f : stale) {
        std::error_code error;
        if (!fs::remove(f, error) && error)
            throw std::runtime_error(f +
                                     ": cannot remove this older export file: " + error.message());
    }
    return stale.size();
}

}  // namespace volpaint
