#include <algorithm>
#include <cstring>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "common/base/byte_order.h"
#include "common/base/file_bytes.h"
#include "common/base/plane_slabs.h"
#include "common/base/volume_error.h"
#include "common/volume/deflate_writer.h"
#include "common/volume/nifti_header.h"
#include "common/volume/volume_io.h"
#include "common/volume/voxel_codec.h"

namespace volpaint {

namespace {

// ITK-SNAP, Slicer and FSLeyes show a volume with NIfTI's label intent as labels.
void mark_as_labels(NiftiHeader& h) {
    h.descrip = "volpaint labels";
    h.intent_code = NiftiHeader::kNiftiIntentLabel;
    h.intent_name = "labels";
}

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

// A .nii's header with the 4 zero bytes (no extensions) before the voxels at offset 352.
std::vector<std::uint8_t> single_file_header(const NiftiHeader& h, bool big_endian) {
    auto header = encode_nifti_header(h, big_endian);
    header.resize(kNiftiSingleFileOffset, 0);
    return header;
}

void check_writable_dims(Dims d, const std::string& path) {
    for (std::int64_t v : {d.x, d.y, d.z})
        if (v < 1 || v > 32767) throw VolumeError(path, "NIfTI-1 dimensions must be 1..32767");
}

// The voxels as the file stores them. The volume's own type in the host's byte order is the
// volume's own memory (a 512^3 export would otherwise copy 512 MiB first); other types are encoded
// into `encoded`.
std::span<const std::uint8_t> stored_voxels(const Volume& volume, DataType type, bool swapped,
                                            std::vector<std::uint8_t>& encoded) {
    const bool same = volume.stored_type() == type ||
                      (type == DataType::UInt8 && volume.stored_type() == DataType::RGB24);
    if (same && !swapped && volume.value_map().identity())
        return {reinterpret_cast<const std::uint8_t*>(volume.stored().data()),
                volume.memory_bytes()};
    encoded = encode_volume(volume, type, swapped);
    return encoded;
}

// Writes `bytes` a few MiB at a time, reporting the fraction written: a 512^3 .nii takes seconds.
void write_in_slices(AtomicFileWriter& file, std::span<const std::uint8_t> bytes,
                     const CompressionProgress& progress) {
    constexpr std::size_t kSliceBytes = std::size_t{4} << 20;
    for (std::size_t at = 0; at < bytes.size(); at += kSliceBytes) {
        file.write(bytes.subspan(at, std::min(kSliceBytes, bytes.size() - at)));
        if (progress) progress(double(at + kSliceBytes) / double(bytes.size()));
    }
}

// Appends one piece to `file`: as its own gzip members when the name ends in .gz (compressed on
// every core, each member written while the next ones are compressed), else as it is.
void append_piece(AtomicFileWriter& file, const std::string& path,
                  std::span<const std::uint8_t> piece, const CompressionProgress& progress) {
    if (path.ends_with(".gz"))
        gzip_members(
            piece, path, {}, [&file](std::span<const std::uint8_t> b) { file.write(b); }, progress);
    else
        write_in_slices(file, piece, progress);
}

// Writes `pieces` one after another as `path`, each through append_piece, so the voxels are never
// copied behind the header. `progress` follows the last piece, the voxels.
void write_pieces(const std::string& path,
                  std::initializer_list<std::span<const std::uint8_t>> pieces,
                  const CompressionProgress& progress) {
    AtomicFileWriter file(path);
    // Compressing or writing is most of the time; the final fsync is the last tenth, and only
    // its end reports 1.
    CompressionProgress writing;
    if (progress) writing = [&progress](double f) { progress(0.9 * std::min(f, 1.0)); };
    std::size_t left = pieces.size();
    for (const auto piece : pieces)
        append_piece(file, path, piece, --left == 0 ? writing : nullptr);
    file.commit();
    if (progress) progress(1.0);
}

void write_header_and_voxels(const std::string& path, const NiftiHeader& h,
                             std::span<const std::uint8_t> voxels, bool big_endian,
                             const CompressionProgress& progress) {
    const bool gz = path.ends_with(".gz");
    if (h.single_file) {
        write_pieces(path, {single_file_header(h, big_endian), voxels}, progress);
        return;
    }
    std::string base = gz ? path.substr(0, path.size() - 3) : path;
    if (!base.ends_with(".hdr"))
        throw VolumeError(path, "a .hdr/.img pair is written through its .hdr name");
    const std::string image = base.substr(0, base.size() - 4) + ".img" + (gz ? ".gz" : "");
    write_pieces(image, {voxels}, progress);
    write_pieces(path, {encode_nifti_header(h, big_endian)}, nullptr);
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
    std::vector<std::uint8_t> encoded;
    write_header_and_voxels(path, h, stored_voxels(volume, type, swapped, encoded),
                            options.big_endian, options.progress);
}

void write_nifti(const std::string& path, const FloatPlanes& source,
                 const std::function<void(double)>& progress) {
    const Dims d = source.dims;
    check_writable_dims(d, path);
    if (host_is_big_endian())
        throw VolumeError(path, "streamed float export needs a little-endian host");
    NiftiHeader h = header_for(d, source.spacing, source.orientation, source.datatype, false);
    if (source.labels) mark_as_labels(h);
    AtomicFileWriter file(path);
    append_piece(file, path, single_file_header(h, false), nullptr);
    // 32 MiB of voxels a slab: eight 4 MiB gzip members to spread over the cores.
    const std::int64_t plane = d.x * d.y;
    const std::int64_t slab = planes_within(32 << 20, plane, sizeof(float));
    std::vector<float> buffer(static_cast<std::size_t>(std::min(slab, d.z) * plane));
    for_each_plane_slab(d.z, slab, [&](std::int64_t first, std::int64_t last) {
        const std::span<float> out(buffer.data(), static_cast<std::size_t>((last - first) * plane));
        source.planes(first, last, out);
        if (source.datatype == DataType::Float32) {
            append_piece(file, path,
                         {reinterpret_cast<const std::uint8_t*>(out.data()), out.size_bytes()},
                         nullptr);
        } else {
            append_piece(file, path, encode_voxels(out, source.datatype, false), nullptr);
        }
        if (progress) progress(0.95 * double(last) / double(d.z));
    });
    file.commit();
    if (progress) progress(1.0);
}

void write_nifti(const std::string& path, const LabelVolume& labels,
                 const CompressionProgress& progress) {
    check_writable_dims(labels.dims(), path);
    NiftiHeader h =
        header_for(labels.dims(), labels.spacing(), labels.orientation, DataType::UInt8, false);
    mark_as_labels(h);
    write_header_and_voxels(path, h, labels.data(), false, progress);
}

void write_raw_with_sidecar(const std::string& raw_path, const Volume& volume, DataType datatype,
                            bool big_endian) {
    const bool rgb = volume.channels() == 3;
    const DataType stored = rgb ? DataType::UInt8 : datatype;
    const bool swapped = big_endian != host_is_big_endian();
    write_file_atomically(raw_path, encode_volume(volume, stored, swapped), false);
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
