#include "common/volume/nifti_reader.h"

#include <algorithm>
#include <cmath>

#include "common/base/byte_order.h"
#include "common/base/volume_error.h"
#include "common/volume/volume_limits.h"
#include "common/volume/voxel_codec.h"

namespace volpaint {

namespace {

constexpr std::int64_t kSlabVoxels = std::int64_t{1} << 20;

VolumeError truncated(const ByteStream& data, std::uint64_t voxel_bytes, std::uint64_t offset,
                      std::uint64_t held) {
    return VolumeError(data.name(), "truncated: header says " + std::to_string(voxel_bytes) +
                                        " bytes of voxel data at offset " + std::to_string(offset) +
                                        ", the file holds " + std::to_string(held));
}

void skip_extensions(ByteStream& data, std::uint64_t offset, std::uint64_t voxel_bytes) {
    const std::uint64_t at = data.position();
    if (offset <= at) return;
    if (offset - at > kNiftiMaxExtensionBytes)
        throw VolumeError(data.name(), "vox_offset " + std::to_string(offset) + " leaves " +
                                           std::to_string(offset - at) +
                                           " bytes of header extensions before the voxels; "
                                           "volpaint reads at most " +
                                           std::to_string(kNiftiMaxExtensionBytes));
    if (data.skip(offset - at) < offset - at) throw truncated(data, voxel_bytes, offset, 0);
}

// The voxels a slab at a time, as the volume keeps them: the buffer grows as stored bytes arrive,
// so a stream that ends early has cost only what it held, not the volume its header promised.
std::vector<std::byte> decode_slabs(const NiftiHeader& h, DataType type, int channels,
                                    ByteStream& data, std::uint64_t offset) {
    const std::int64_t voxels = h.dims().count();
    const std::size_t stored = bytes_per_voxel(type);
    const DataType kept = kept_type(type);
    std::vector<std::byte> values;
    values.reserve(static_cast<std::size_t>(voxels) * channels *  // reserved, not yet touched
                   (kept == DataType::RGB24 ? 1 : bytes_per_voxel(kept)));
    std::vector<std::uint8_t> slab(static_cast<std::size_t>(std::min(voxels, kSlabVoxels)) *
                                   stored);
    for (std::int64_t done = 0; done < voxels;) {
        const auto count = static_cast<std::size_t>(std::min(voxels - done, kSlabVoxels));
        const auto bytes = std::span(slab).first(count * stored);
        const std::size_t got = data.read(bytes);
        if (got < bytes.size())
            throw truncated(data, static_cast<std::uint64_t>(voxels) * stored, offset,
                            static_cast<std::uint64_t>(done) * stored + got);
        append_kept(bytes, type, h.swapped, h.scl_slope, h.scl_inter, values);
        done += static_cast<std::int64_t>(count);
    }
    return values;
}

void refuse_trailing_data(ByteStream& data, std::uint64_t offset, std::uint64_t voxel_bytes) {
    const std::uint64_t more = data.skip(kNiftiTrailingSlack + 1);
    if (more > kNiftiTrailingSlack)
        throw VolumeError(data.name(),
                          "trailing data: more than " + std::to_string(kNiftiTrailingSlack) +
                              " bytes follow the " + std::to_string(voxel_bytes) +
                              " bytes of voxel data the header declares at offset " +
                              std::to_string(offset) + (data.compressed() ? " (inflated)" : "") +
                              "; the header does not describe this file's data");
}

}  // namespace

std::vector<std::uint8_t> read_nifti_header_bytes(ByteStream& in) {
    std::vector<std::uint8_t> head(kNiftiHeaderBytes);
    head.resize(in.read(head));
    if (head.size() < 4) return head;
    const auto sizeof_hdr = load_value<std::int32_t>(head.data(), false);
    if (sizeof_hdr != 540 && byteswap_value(sizeof_hdr) != 540) return head;
    const std::size_t held = head.size();
    head.resize(kNifti2HeaderBytes);
    head.resize(held + in.read(std::span(head).subspan(held)));
    return head;
}

Volume read_nifti_voxels(const NiftiHeader& h, ByteStream& data, const std::string& header_path,
                         const LoadOptions& options) {
    const DataType type = data_type_from_nifti(h.datatype, header_path);
    const int channels = type == DataType::RGB24 ? 3 : 1;
    checked_kept_bytes(h.dims(), channels, type, memory_limit_of(options), header_path);
    const auto offset = static_cast<std::uint64_t>(h.vox_offset);
    const std::uint64_t voxel_bytes =
        static_cast<std::uint64_t>(h.dims().count()) * bytes_per_voxel(type);
    skip_extensions(data, offset, voxel_bytes);
    std::vector<std::byte> values = decode_slabs(h, type, channels, data, offset);
    refuse_trailing_data(data, offset, voxel_bytes);
    const KeptLayout kept = kept_layout(type, h.scl_slope, h.scl_inter);
    Volume volume(h.dims(), channels, nifti_spacing(h), kept.type, kept.map, std::move(values));
    volume.orientation = h.orientation;
    volume.source.path = header_path;
    volume.source.datatype = type;
    apply_nonfinite_policy(volume, options.nonfinite == NonFinitePolicy::Reject, data.name());
    return volume;
}

}  // namespace volpaint
