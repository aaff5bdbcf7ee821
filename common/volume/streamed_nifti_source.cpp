#include "common/volume/streamed_nifti_source.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include "common/base/volume_error.h"
#include "common/volume/read_checks.h"
#include "common/volume/volume_limits.h"

namespace volpaint {

namespace {

VoxelFileLayout gzip_layout(const std::string& path) {
    const auto file = gzip_nifti_voxel_file(path);
    if (!file) throw VolumeError(path, "not a NIfTI whose voxels can be read in pieces");
    return *file;
}

}  // namespace

StreamedNiftiSource::StreamedNiftiSource(const std::string& path, bool keep_file_axes)
    : file_(gzip_layout(path)), axes_(file_axes(file_, keep_file_axes)) {
    layout_.type = file_.type;
    layout_.channels = file_.channels;
    layout_.map = file_.type == DataType::RGB24 ? ValueMap{} : file_.map;
    layout_.spacing = axes_.spacing;
    layout_.orientation = axes_.orientation;
    layout_.levels = {SourceLevel{.dims = axes_.dims}};
    checked_stored_bytes(file_.dims, file_.channels, element_bytes(file_.type),
                         std::numeric_limits<std::uint64_t>::max(), file_.name);
    plane_bytes_ = file_.dims.x * file_.dims.y * static_cast<std::int64_t>(voxel_bytes(layout_));
    planes_ = file_.dims.z;
}

int StreamedNiftiSource::stream_starts() const {
    const std::lock_guard lock(mutex_);
    return starts_;
}

void StreamedNiftiSource::restart() const {
    stream_.reset();
    stream_.emplace(ByteStream::open_file(file_.data_file));
    ++starts_;
    if (stream_->skip(file_.offset) != file_.offset)
        throw VolumeError(file_.data_file,
                          "ends before its voxels, at offset " + std::to_string(file_.offset));
    next_plane_ = window_first_ = window_planes_ = 0;
}

// Makes the window hold file planes [first, last).
void StreamedNiftiSource::cover(std::int64_t first, std::int64_t last) const {
    if (!stream_ || first < window_first_) restart();
    // Keep the planes already inflated that are still wanted.
    const std::int64_t keep_from = std::max(first, window_first_);
    const std::int64_t window_end = window_first_ + window_planes_;
    const std::int64_t kept = std::max<std::int64_t>(0, window_end - keep_from);
    if (kept > 0 && keep_from > window_first_)
        std::memmove(window_.data(), window_.data() + (keep_from - window_first_) * plane_bytes_,
                     static_cast<std::size_t>(kept * plane_bytes_));
    window_first_ = kept > 0 ? keep_from : first;
    window_planes_ = kept;
    if (next_plane_ < first) {
        const auto skip = static_cast<std::uint64_t>((first - next_plane_) * plane_bytes_);
        if (stream_->skip(skip) != skip)
            throw VolumeError(file_.data_file, "ends before plane " + std::to_string(first) +
                                                   " of the " + std::to_string(planes_) +
                                                   " its header declares");
        next_plane_ = first;
    }
    window_.resize(static_cast<std::size_t>((last - window_first_) * plane_bytes_));
    const std::int64_t from = window_first_ + window_planes_;
    if (last <= from) return;
    const auto want = static_cast<std::size_t>((last - from) * plane_bytes_);
    std::span<std::uint8_t> into(
        reinterpret_cast<std::uint8_t*>(window_.data()) + (from - window_first_) * plane_bytes_,
        want);
    const std::size_t got = stream_->read(into);
    if (got != want) {
        stream_.reset();
        throw VolumeError(file_.data_file,
                          "ends inside plane " +
                              std::to_string(from + static_cast<std::int64_t>(got) / plane_bytes_) +
                              " of the " + std::to_string(planes_) + " its header declares");
    }
    if (file_.swapped)
        swap_elements(std::as_writable_bytes(std::span(into)), element_bytes(file_.type));
    next_plane_ = last;
    window_planes_ = last - window_first_;
}

void StreamedNiftiSource::read(int level, const VoxelBox& box, std::span<std::byte> out) const {
    check_read(layout_, level, box, out.size(), name());
    if (box.empty()) return;
    // The file voxel indices of the box's corners bound its file planes (the map is linear).
    std::int64_t lo = std::numeric_limits<std::int64_t>::max(), hi = 0;
    for (int c = 0; c < 8; ++c) {
        const std::int64_t at =
            axes_.index(c & 1 ? box.hi[0] - 1 : box.lo[0], c & 2 ? box.hi[1] - 1 : box.lo[1],
                        c & 4 ? box.hi[2] - 1 : box.lo[2]);
        lo = std::min(lo, at);
        hi = std::max(hi, at);
    }
    const std::int64_t plane_voxels = file_.dims.x * file_.dims.y;
    const std::int64_t first = lo / plane_voxels, last = hi / plane_voxels + 1;
    const std::lock_guard lock(mutex_);
    cover(first, last);
    const std::size_t voxel = voxel_bytes(layout_);
    const std::int64_t origin = window_first_ * plane_voxels;
    std::byte* to = out.data();
    for (std::int64_t z = box.lo[2]; z < box.hi[2]; ++z)
        for (std::int64_t y = box.lo[1]; y < box.hi[1]; ++y) {
            std::int64_t at = axes_.index(box.lo[0], y, z) - origin;
            if (axes_.step[0] == 1) {
                const auto bytes = static_cast<std::size_t>(box.hi[0] - box.lo[0]) * voxel;
                std::memcpy(to, window_.data() + at * static_cast<std::int64_t>(voxel), bytes);
                to += bytes;
                continue;
            }
            for (std::int64_t x = box.lo[0]; x < box.hi[0]; ++x, at += axes_.step[0], to += voxel)
                std::memcpy(to, window_.data() + at * static_cast<std::int64_t>(voxel), voxel);
        }
}

}  // namespace volpaint
