#include "protocol/brick_store.h"

#include <algorithm>
#include <unordered_set>

namespace volpaint::protocol {

void BrickStore::bind(const SourceDescription& source) {
    std::lock_guard lock(mutex_);
    if (!source_) source_ = source;
    changed_.notify_all();
}

std::optional<SourceDescription> BrickStore::source() const {
    std::lock_guard lock(mutex_);
    return source_;
}

bool BrickStore::settled(std::uint64_t key) const {
    return held_.count(key) || failed_.count(key);
}

std::vector<WireBrick> BrickStore::outstanding(std::size_t max) const {
    std::lock_guard lock(mutex_);
    std::vector<WireBrick> out;
    std::unordered_set<std::uint64_t> taken;
    for (const auto* list : {&frame_wants_, &read_wants_})
        for (const auto& b : *list) {
            if (out.size() == max) return out;
            const auto key = pack(b);
            if (!settled(key) && taken.insert(key).second) out.push_back(b);
        }
    return out;
}

std::uint64_t BrickStore::wants_version() const {
    std::lock_guard lock(mutex_);
    return wants_version_;
}

void BrickStore::put(const WireBrick& brick, BrickBytes bytes, std::size_t wire_bytes) {
    std::lock_guard lock(mutex_);
    stats_.bytes_received += wire_bytes;
    const auto key = pack(brick);
    if (held_.count(key)) {
        stats_.duplicates++;
        return;
    }
    stats_.bricks_received++;
    stats_.voxel_bytes += bytes->size();
    stats_.held_bytes += bytes->size();
    used_[key] = tick_;
    held_.emplace(key, std::move(bytes));
    std::erase_if(read_wants_, [&](const WireBrick& b) { return b == brick; });
    changed_.notify_all();
}

void BrickStore::unreadable(const WireBrick& brick, const std::string& reason) {
    std::lock_guard lock(mutex_);
    failed_.emplace(pack(brick), reason);
    changed_.notify_all();
}

void BrickStore::count_hash_failure() {
    std::lock_guard lock(mutex_);
    stats_.hash_failures++;
}
void BrickStore::count_request() {
    std::lock_guard lock(mutex_);
    stats_.requests_sent++;
}
void BrickStore::count_connection() {
    std::lock_guard lock(mutex_);
    stats_.connections++;
}

void BrickStore::fail_all(const std::string& reason) {
    std::lock_guard lock(mutex_);
    if (fatal_.empty()) fatal_ = reason;
    changed_.notify_all();
}

void BrickStore::set_connection_error(const std::string& text) {
    std::lock_guard lock(mutex_);
    connection_error_ = text;
}

void BrickStore::want(std::vector<WireBrick> bricks) {
    std::lock_guard lock(mutex_);
    if (bricks == frame_wants_) return;  // the same list every frame costs no request
    frame_wants_ = std::move(bricks);
    ++wants_version_;
    ++tick_;
    for (const auto& b : frame_wants_)
        if (const auto it = used_.find(pack(b)); it != used_.end()) it->second = tick_;
    trim();
}

void BrickStore::set_budget(std::size_t bytes, int pinned_from) {
    std::lock_guard lock(mutex_);
    budget_ = bytes;
    pinned_from_ = pinned_from;
    trim();
}

void BrickStore::trim() {
    if (budget_ == 0 || stats_.held_bytes <= budget_) return;
    std::unordered_set<std::uint64_t> waited;
    for (const auto& b : read_wants_) waited.insert(pack(b));
    std::vector<std::pair<std::uint64_t, std::uint64_t>> order;  // tick, key
    for (const auto& [key, tick] : used_)
        if (tick < tick_ && unpack(key).level < pinned_from_ && !waited.count(key))
            order.emplace_back(tick, key);
    std::sort(order.begin(), order.end());
    for (const auto& [tick, key] : order) {
        if (stats_.held_bytes <= budget_) break;
        const auto it = held_.find(key);
        stats_.held_bytes -= it->second->size();
        held_.erase(it);
        used_.erase(key);
        stats_.evicted++;
    }
}

void BrickStore::want_also(const std::vector<WireBrick>& bricks) {
    std::lock_guard lock(mutex_);
    bool added = false;
    for (const auto& b : bricks)
        if (!settled(pack(b)) &&
            std::find(read_wants_.begin(), read_wants_.end(), b) == read_wants_.end()) {
            read_wants_.push_back(b);
            added = true;
        }
    if (added) ++wants_version_;
}

BrickBytes BrickStore::brick(const WireBrick& brick) const {
    std::lock_guard lock(mutex_);
    const auto it = held_.find(pack(brick));
    return it == held_.end() ? nullptr : it->second;
}

std::string BrickStore::wait(const std::vector<WireBrick>& bricks,
                             std::chrono::steady_clock::time_point deadline,
                             std::size_t& missing) const {
    std::unique_lock lock(mutex_);
    std::string why;
    const auto done = [&] {
        missing = 0;
        for (const auto& b : bricks) {
            const auto key = pack(b);
            if (const auto f = failed_.find(key); f != failed_.end()) why = f->second;
            if (!held_.count(key)) ++missing;
        }
        if (!fatal_.empty()) why = fatal_;
        return missing == 0 || !why.empty();
    };
    if (!changed_.wait_until(lock, deadline, done)) return "";
    return missing == 0 ? std::string() : why;
}

bool BrickStore::wait_bound(std::chrono::steady_clock::time_point deadline) const {
    std::unique_lock lock(mutex_);
    return changed_.wait_until(lock, deadline, [&] { return source_.has_value(); });
}

BrickStats BrickStore::stats() const {
    std::lock_guard lock(mutex_);
    return stats_;
}

std::string BrickStore::connection_error() const {
    std::lock_guard lock(mutex_);
    return connection_error_;
}

}  // namespace volpaint::protocol
