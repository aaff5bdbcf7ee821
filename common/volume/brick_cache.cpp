#include "common/volume/brick_cache.h"

#include <algorithm>
#include <cstring>
#include <functional>

#include "common/volume/read_checks.h"

namespace volpaint {

namespace {

VoxelBox intersection(const VoxelBox& a, const VoxelBox& b) {
    VoxelBox r;
    for (int i = 0; i < 3; ++i) {
        r.lo[i] = std::max(a.lo[i], b.lo[i]);
        r.hi[i] = std::min(a.hi[i], b.hi[i]);
    }
    return r;
}

std::int64_t width(const VoxelBox& box, int axis) {
    return box.hi[axis] - box.lo[axis];
}

// Byte offset of voxel p within `box`'s voxels (x fastest).
std::size_t offset_in(const VoxelBox& box, std::int64_t x, std::int64_t y, std::int64_t z,
                      std::size_t voxel) {
    return static_cast<std::size_t>(((z - box.lo[2]) * width(box, 1) + (y - box.lo[1])) *
                                        width(box, 0) +
                                    (x - box.lo[0])) *
           voxel;
}

}  // namespace

std::size_t BrickKeyHash::operator()(const BrickKey& key) const {
    std::size_t h = std::hash<int>{}(key.level);
    for (std::int64_t i : key.index) h = h * 1000003u ^ std::hash<std::int64_t>{}(i);
    return h;
}

BrickCache::BrickCache(std::shared_ptr<const VoxelSource> source, std::uint64_t budget_bytes)
    : source_(std::move(source)),
      budget_(budget_bytes),
      voxel_bytes_(voxel_bytes(source_->layout())),
      memory_(BrickMemory::make(std::size_t(kBrickEdge) * kBrickEdge * kBrickEdge * voxel_bytes_)),
      worker_([this](std::stop_token stop) { serve_read_ahead(stop); }) {
    for (const SourceLevel& level : source_->layout().levels) grids_.emplace_back(level.dims);
}

BrickCache::~BrickCache() {
    worker_.request_stop();  // wakes the wait in serve_read_ahead; the jthread joins
}

BrickCache::Brick BrickCache::load(const BrickKey& key) const {
    const VoxelBox box = grid(key.level).box(key.index);
    const auto bytes = static_cast<std::size_t>(box.count()) * voxel_bytes_;
    if (bytes > memory_->slot_bytes()) {  // a grid of another edge: a slot of its own
        auto own = BrickMemory::make(bytes)->take(bytes);
        source_->read(key.level, box, own->bytes());
        return own;
    }
    auto slot = memory_->take(bytes);
    source_->read(key.level, box, slot->bytes());
    return slot;
}

void BrickCache::hold(const BrickKey& key, Brick bytes) const {
    const std::uint64_t size = bytes->size();
    if (size > budget_ || held_.contains(key)) return;
    while (stats_.resident_bytes + size > budget_) {
        const auto victim = held_.find(lru_.back());
        stats_.resident_bytes -= victim->second.bytes->size();
        held_.erase(victim);
        lru_.pop_back();
        ++stats_.evictions;
    }
    lru_.push_front(key);
    held_.emplace(key, Entry{std::move(bytes), lru_.begin()});
    stats_.resident_bytes += size;
}

BrickCache::Brick BrickCache::brick(const BrickKey& key) const {
    std::unique_lock lock(mutex_);
    for (;;) {
        if (const auto it = held_.find(key); it != held_.end()) {
            lru_.splice(lru_.begin(), lru_, it->second.at);
            ++stats_.hits;
            return it->second.bytes;
        }
        if (!loading_.contains(key)) break;
        changed_.wait(lock);  // another thread reads it: take its copy
    }
    ++stats_.misses;
    return load_and_hold(key, lock);
}

BrickCache::Brick BrickCache::load_and_hold(const BrickKey& key,
                                            std::unique_lock<std::mutex>& lock) const {
    loading_.insert(key);
    lock.unlock();
    Brick bytes;
    try {
        bytes = load(key);
    } catch (...) {
        lock.lock();
        loading_.erase(key);
        changed_.notify_all();
        throw;
    }
    lock.lock();
    loading_.erase(key);
    hold(key, bytes);
    changed_.notify_all();
    return bytes;
}

void BrickCache::copy_part(const BrickKey& key, std::span<const std::byte> bytes,
                           const VoxelBox& box, std::span<std::byte> out) const {
    const VoxelBox from = grid(key.level).box(key.index);
    const VoxelBox part = intersection(from, box);
    const std::size_t row = static_cast<std::size_t>(width(part, 0)) * voxel_bytes_;
    for (std::int64_t z = part.lo[2]; z < part.hi[2]; ++z)
        for (std::int64_t y = part.lo[1]; y < part.hi[1]; ++y)
            std::memcpy(out.data() + offset_in(box, part.lo[0], y, z, voxel_bytes_),
                        bytes.data() + offset_in(from, part.lo[0], y, z, voxel_bytes_), row);
}

void BrickCache::read(int level, const VoxelBox& box, std::span<std::byte> out) const {
    check_read(layout(), level, box, out.size(), name());
    if (box.empty()) return;
    const BrickGrid& g = grid(level);
    const auto first = g.brick_of(box.lo[0], box.lo[1], box.lo[2]);
    const auto last = g.brick_of(box.hi[0] - 1, box.hi[1] - 1, box.hi[2] - 1);
    BrickKey key{.level = level, .index = {}};
    for (key.index[2] = first[2]; key.index[2] <= last[2]; ++key.index[2])
        for (key.index[1] = first[1]; key.index[1] <= last[1]; ++key.index[1])
            for (key.index[0] = first[0]; key.index[0] <= last[0]; ++key.index[0])
                copy_part(key, brick(key)->bytes(), box, out);
}

bool BrickCache::resident(const BrickKey& key) const {
    const std::lock_guard lock(mutex_);
    return held_.contains(key);
}

void BrickCache::read_ahead(int level, const VoxelBox& box, std::array<int, 3> direction,
                            int depth) const {
    check_box(layout(), level, box, name());
    if (box.empty()) return;
    const BrickGrid& g = grid(level);
    const auto counts = g.counts();
    auto first = g.brick_of(box.lo[0], box.lo[1], box.lo[2]);
    auto last = g.brick_of(box.hi[0] - 1, box.hi[1] - 1, box.hi[2] - 1);
    std::deque<BrickKey> wanted;
    for (int step = 1; step <= depth; ++step) {
        std::array<std::int64_t, 3> lo{}, hi{};
        for (int a = 0; a < 3; ++a) {
            // Along a moving axis: the layer `step` bricks past the box's end in that direction.
            const std::int64_t edge = direction[a] > 0 ? last[a] : first[a];
            lo[a] = direction[a] == 0 ? first[a] : edge + direction[a] * step;
            hi[a] = direction[a] == 0 ? last[a] : lo[a];
            lo[a] = std::max<std::int64_t>(lo[a], 0);
            hi[a] = std::min<std::int64_t>(hi[a], counts[a] - 1);
        }
        BrickKey key{.level = level, .index = {}};
        for (key.index[2] = lo[2]; key.index[2] <= hi[2]; ++key.index[2])
            for (key.index[1] = lo[1]; key.index[1] <= hi[1]; ++key.index[1])
                for (key.index[0] = lo[0]; key.index[0] <= hi[0]; ++key.index[0])
                    wanted.push_back(key);
    }
    const std::lock_guard lock(mutex_);
    queue_.clear();
    for (const BrickKey& key : wanted)
        if (!held_.contains(key)) queue_.push_back(key);
    changed_.notify_all();
}

void BrickCache::serve_read_ahead(std::stop_token stop) const {
    std::unique_lock lock(mutex_);
    while (changed_.wait(lock, stop, [&] { return !queue_.empty(); })) {
        const BrickKey key = queue_.front();
        queue_.pop_front();
        if (held_.contains(key) || loading_.contains(key)) continue;
        ++read_ahead_busy_;
        try {
            load_and_hold(key, lock);
            ++stats_.read_ahead_loads;
        } catch (...) {
            // Left for the read that needs it, which reports the error to its caller.
        }
        --read_ahead_busy_;
        changed_.notify_all();
    }
}

void BrickCache::wait_for_read_ahead() const {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return queue_.empty() && read_ahead_busy_ == 0; });
}

BrickCacheStats BrickCache::stats() const {
    const std::lock_guard lock(mutex_);
    BrickCacheStats s = stats_;
    s.resident_bricks = held_.size();
    return s;
}

}  // namespace volpaint
