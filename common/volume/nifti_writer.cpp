#include <cstring>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "common/base/byte_order.h"
#include "common/base/file_bytes.h"
#include "common/base/volume_error.h"
#include "common/volume/nifti_header.h"
#include "common/volume/volume_io.h"
#include "common/volume/voxel_codec.h"

namespace volpaint {

namespace {

NiftiHeader header_for(Dims d, Spacing s, const Orientation& o, DataType type, bool pair) {
    NiftiHeader h;
    h.single_file = !pair;
    h.dim = {3, d.x, d.y, d.z, 1, 1, 1, 1};
    h.datatype = nifti_code(type);
    h.bitpix = static_cast<std::int16_t>(8 * bytes_per_voxel(type));
    h.pixdim = {o.qfac, s.x, s.y, s.z, 0, 0, 0, 0};
    h.vox_offset = pair ? 0.0 : static_cast<double>(kNiftiSingleFileOffset);
    h.scl_slope = 1.0f;
    h.scl_inter = 0.0f;
    h.orientation = o;
    h.descrip = "volpaint";
    return h;
}

void check_writable_dims(Dims d, const std::string& path) {
    for (std::int64_t v : {d.x, d.y, d.z})
        if (v < 1 || v > 32767) throw VolumeError(path, "NIfTI-1 dimensions must be 1..32767");
}

void write_header_and_voxels(const std::string& path, const NiftiHeader& h,
                             const std::vector<std::uint8_t>& voxels, bool big_endian) {
    const bool gz = path.ends_with(".gz");
    auto header = encode_nifti_header(h, big_endian);
    if (h.single_file) {
        header.resize(kNiftiSingleFileOffset, 0);  // 4 zero bytes: no extensions
        header.insert(header.end(), voxels.begin(), voxels.end());
        write_file_atomically(path, header, gz);
        return;
    }
    std::string base = gz ? path.substr(0, path.size() - 3) : path;
    if (!base.ends_with(".hdr"))
        throw VolumeError(path, "a .hdr/.img pair is written through its .hdr name");
    const std::string image = base.substr(0, base.size() - 4) + ".img" + (gz ? ".gz" : "");
    write_file_atomically(image, voxels, gz);
    write_file_atomically(path, header, gz);
}

}  // namespace

void write_nifti(const std::string& path, const Volume& volume, const NiftiWriteOptions& options) {
    check_writable_dims(volume.dims(), path);
    DataType type = volume.channels() == 3 ? DataType::RGB24 : options.datatype;
    if (volume.channels() == 1 && type == DataType::RGB24)
        throw VolumeError(path, "RGB24 needs a 3-channel volume");
    const bool swapped = options.big_endian != host_is_big_endian();
    const NiftiHeader h =
        header_for(volume.dims(), volume.spacing(), volume.orientation, type, options.pair);
    write_header_and_voxels(path, h, encode_voxels(volume.data(), type, swapped),
                            options.big_endian);
}

void write_nifti(const std::string& path, const LabelVolume& labels) {
    check_writable_dims(labels.dims(), path);
    NiftiHeader h =
        header_for(labels.dims(), labels.spacing(), labels.orientation, DataType::UInt8, false);
    h.descrip = "volpaint labels";
    write_header_and_voxels(path, h, labels.data(), false);
}

void write_raw_with_sidecar(const std::string& raw_path, const Volume& volume, DataType datatype,
                            bool big_endian) {
    const bool rgb = volume.channels() == 3;
    const DataType stored = rgb ? DataType::UInt8 : datatype;
    const bool swapped = big_endian != host_is_big_endian();
    write_file_atomically(raw_path, encode_voxels(volume.data(), stored, swapped), false);
    const Spacing s = volume.spacing();
    const Dims d = volume.dims();
    const nlohmann::json sidecar = {
        {"format", "volpaint-raw/1"},
        {"file", std::filesystem::path(raw_path).filename().string()},
        {"dims", {d.x, d.y, d.z}},
        {"datatype", to_string(rgb ? DataType::RGB24 : datatype)},
        {"endianness", big_endian ? "big" : "little"},
        {"spacing", {s.x, s.y, s.z}},
        {"channels", volume.channels()},
    };
    const std::string text = sidecar.dump(2) + "\n";
    write_file_atomically(
        raw_path + ".json",
        std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()), false);
}

}  // namespace volpaint
