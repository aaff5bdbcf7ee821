#include "common/volume/raw_sidecar.h"

#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/base/file_bytes.h"
#include "common/base/volume_error.h"
#include "common/volume/data_file_reference.h"

namespace volpaint {

namespace {

nlohmann::json parse_sidecar(const std::string& sidecar_path) {
    const auto text = read_file_bytes(sidecar_path, 1 << 20);
    try {
        return nlohmann::json::parse(text.begin(), text.end());
    } catch (const nlohmann::json::exception& e) {
        throw VolumeError(sidecar_path, std::string("sidecar is not valid JSON: ") + e.what());
    }
}

RawSidecar sidecar_fields(const nlohmann::json& j, const std::string& sidecar_path,
                          bool allow_outside_data_files) {
    if (j.value("format", "") != "volpaint-raw/1")
        throw VolumeError(sidecar_path, "sidecar format must be \"volpaint-raw/1\"");
    const auto dims = j.at("dims").get<std::vector<std::int64_t>>();
    if (dims.size() != 3) throw VolumeError(sidecar_path, "dims must have 3 entries");
    RawSidecar r;
    r.dims = {dims[0], dims[1], dims[2]};
    r.type = data_type_from_string(j.at("datatype").get<std::string>());
    const std::string endian = j.value("endianness", "little");
    if (endian != "little" && endian != "big")
        throw VolumeError(sidecar_path, "endianness must be \"little\" or \"big\"");
    r.big_endian = endian == "big";
    r.channels = j.value("channels", r.type == DataType::RGB24 ? 3 : 1);
    if (r.channels != 1 && r.channels != 3)
        throw VolumeError(sidecar_path, "channels must be 1 or 3");
    if (r.type == DataType::RGB24 && r.channels != 3)
        throw VolumeError(sidecar_path, "rgb24 data has 3 channels");
    const auto spacing = j.value("spacing", std::vector<float>{1, 1, 1});
    if (spacing.size() != 3 || !(spacing[0] > 0 && spacing[1] > 0 && spacing[2] > 0))
        throw VolumeError(sidecar_path, "spacing must be 3 positive numbers");
    r.spacing = {spacing[0], spacing[1], spacing[2]};
    r.offset = j.value("offset", std::uint64_t{0});
    r.data_file =
        resolve_data_file(sidecar_path, j.at("file").get<std::string>(), allow_outside_data_files);
    return r;
}

}  // namespace

RawSidecar read_raw_sidecar(const std::string& sidecar_path, bool allow_outside_data_files) {
    const nlohmann::json j = parse_sidecar(sidecar_path);
    try {
        return sidecar_fields(j, sidecar_path, allow_outside_data_files);
    } catch (const nlohmann::json::exception& e) {
        throw VolumeError(sidecar_path, std::string("bad sidecar field: ") + e.what());
    } catch (const std::invalid_argument& e) {
        throw VolumeError(sidecar_path, e.what());
    }
}

std::string sidecar_for(const std::string& path) {
    if (path.ends_with(".json")) return path;
    if (std::filesystem::exists(path + ".json")) return path + ".json";
    throw VolumeError(path,
                      "unknown volume format (expected .nii, .nii.gz, .hdr/.img, .nrrd, .nhdr, "
                      ".mha, .mhd, .tif, .tiff, .dcm, a DICOM or TIFF folder, or a raw file with "
                      "a JSON sidecar named <file>.json)");
}

}  // namespace volpaint
