#include "renderer/remote_volume.h"

#include <algorithm>
#include <cstdio>
#include <utility>

namespace volpaint {

namespace {
std::size_t level_bytes(const SourceLayout& layout, int level) {
    return std::size_t(layout.levels[std::size_t(level)].dims.count()) * voxel_bytes(layout);
}

VoxelBox whole(const Dims& d) {
    return {{0, 0, 0}, {d.x, d.y, d.z}};
}
}  // namespace

std::optional<int> coarse_level(const SourceLayout& layout, std::size_t bytes) {
    std::size_t total = 0;
    std::optional<int> fits;
    for (int level = int(layout.levels.size()) - 1; level >= 1; --level) {
        total += level_bytes(layout, level);
        if (total > bytes) break;
        fits = level;
    }
    return fits;
}

RemoteBricks::RemoteBricks(std::shared_ptr<protocol::RemoteSource> remote, int held_level)
    : remote_(std::move(remote)), held_(held_level) {}

void RemoteBricks::read(int level, const VoxelBox& box, std::span<std::byte> out) const {
    remote_->read(level, box, out);
}

bool RemoteBricks::holds(int level, const VoxelBox& box) const {
    if (level >= held_) return true;
    for (const BrickKey& k : bricks_under(layout(), level, box))
        if (!remote_->brick(k)) return false;
    return true;
}

void RemoteBricks::want(std::vector<BrickKey> bricks) const {
    remote_->request(bricks);
}

RemoteVolume::RemoteVolume(protocol::ClientOptions options, std::size_t first_frame_bytes,
                           std::size_t brick_bytes)
    : remote_(protocol::RemoteSource::connect(std::move(options))),
      first_frame_bytes_(first_frame_bytes),
      brick_bytes_(brick_bytes) {}

std::uint64_t RemoteVolume::id() const {
    return remote_->description().id;
}

std::uint64_t RemoteVolume::bytes_received() const {
    return remote_->stats().bytes_received;
}

bool RemoteVolume::ready() {
    if (volume_ || !failure_.empty()) return bool(volume_);
    if (!remote_->described()) return false;
    const SourceLayout& layout = remote_->layout();
    if (!level_) {
        level_ = coarse_level(layout, first_frame_bytes_);
        if (!level_) {
            failure_ = remote_->name() + ": no level of " + std::to_string(layout.levels.size()) +
                       " but level 0 fits " + std::to_string(first_frame_bytes_ >> 10) + " KiB";
            return false;
        }
        for (int level = int(layout.levels.size()) - 1; level >= *level_; --level)
            for (const BrickKey& k :
                 bricks_under(layout, level, whole(layout.levels[std::size_t(level)].dims)))
                coarse_.push_back(k);
        remote_->set_budget(brick_bytes_, *level_);
        remote_->request(coarse_);
    }
    const bool all = std::all_of(coarse_.begin(), coarse_.end(),
                                 [&](const BrickKey& k) { return bool(remote_->brick(k)); });
    if (!all) return false;
    const Dims d = layout.levels[std::size_t(*level_)].dims;
    const float f = float(std::int64_t(1) << *level_);
    auto v = std::make_shared<Volume>(
        d, layout.channels,
        Spacing{layout.spacing.x * f, layout.spacing.y * f, layout.spacing.z * f}, layout.type,
        layout.map);
    remote_->read(*level_, whole(d), v->stored());  // held: no wait
    v->orientation = layout.orientation;
    v->source.path = remote_->name();
    v->source.datatype = layout.type;
    volume_ = std::move(v);
    bricks_ = std::make_shared<RemoteBricks>(remote_, *level_);
    ready_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    ready_bytes_ = bytes_received();
    return true;
}

std::string RemoteVolume::summary() const {
    if (!volume_) return {};
    char text[160];
    std::snprintf(text, sizeof text,
                  "level %d (%s) of %zu held whole after %.2f s and %.1f MiB of bricks", *level_,
                  to_string(volume_->dims()).c_str(), remote_->layout().levels.size(), ready_s_,
                  double(ready_bytes_) / double(1 << 20));
    return "streamed: " + std::string(text);
}

std::string RemoteVolume::progress() const {
    if (coarse_.empty()) return "brick source";
    if (volume_)
        return "bricks " + std::to_string(remote_->stats().bricks_received) + " (" +
               std::to_string(bytes_received() >> 20) + " MiB)";
    const auto held = std::count_if(coarse_.begin(), coarse_.end(),
                                    [&](const BrickKey& k) { return bool(remote_->brick(k)); });
    return "coarse level " + std::to_string(int(100 * held / std::ptrdiff_t(coarse_.size()))) + "%";
}

}  // namespace volpaint
