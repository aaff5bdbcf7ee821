#include "common/volume/volume_format.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <string_view>

namespace volpaint {

namespace {

bool folder_holds_tiff(const std::filesystem::path& folder) {
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        const std::string ext = lower_case(entry.path().extension().string());
        if (ext == ".tif" || ext == ".tiff") return true;
    }
    return false;
}

// DICOM Part 10 files carry "DICM" after a 128-byte preamble, whatever their name.
bool has_dicom_mark(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    char mark[132] = {};
    return in.read(mark, sizeof mark) && std::string_view(mark + 128, 4) == "DICM";
}

}  // namespace

std::string lower_case(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

std::optional<ItkFormat> itk_format_of(const std::string& path) {
    if (std::filesystem::is_directory(path))
        return folder_holds_tiff(path) ? ItkFormat::Tiff : ItkFormat::Dicom;
    const std::string name = lower_case(path);
    for (const char* ext : {".nrrd", ".nhdr"})
        if (name.ends_with(ext)) return ItkFormat::Nrrd;
    for (const char* ext : {".mha", ".mhd"})
        if (name.ends_with(ext)) return ItkFormat::MetaImage;
    for (const char* ext : {".tif", ".tiff"})
        if (name.ends_with(ext)) return ItkFormat::Tiff;
    if (name.ends_with(".dcm") || has_dicom_mark(path)) return ItkFormat::Dicom;
    return std::nullopt;
}

}  // namespace volpaint
