#include "renderer/brick_residency.h"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace volpaint {

namespace {
BrickKey coarse_key(const BrickGrid& grid, std::int64_t linear, int level) {
    const auto i = grid.unlinear(linear);
    return {level, {i[0] >> level, i[1] >> level, i[2] >> level}};
}
}  // namespace

BrickResidency::BrickResidency(Dims level0, std::array<int, 3> slots, int levels)
    : grid_(level0), slots_(slots), levels_(std::max(1, levels)) {
    if (slots[0] <= 0 || slots[1] <= 0 || slots[2] <= 0)
        throw std::invalid_argument("brick atlas: no slot fits the texture budget");
    slot_.resize(std::size_t(slot_count()));
    pages_.assign(std::size_t(grid_.brick_count()) * 4, 0);
    shown_.assign(std::size_t(grid_.brick_count()), kNoBrick);
}

std::array<int, 3> BrickResidency::slot_position(int slot) const {
    return {slot % slots_[0], (slot / slots_[0]) % slots_[1], slot / (slots_[0] * slots_[1])};
}

std::vector<BrickUpload> BrickResidency::resident() const {
    std::vector<BrickUpload> out;
    for (std::size_t s = 0; s < slot_.size(); ++s)
        if (slot_[s].used) out.push_back({slot_[s].key, int(s)});
    return out;
}

void BrickResidency::clear() {
    for (Slot& s : slot_) s = Slot{};
    slot_of_.clear();
    std::fill(pages_.begin(), pages_.end(), 0);
    std::fill(shown_.begin(), shown_.end(), kNoBrick);
}

BrickResidency::KeyOrder BrickResidency::order_of(const BrickKey& key) {
    return {key.level, key.index[0], key.index[1], key.index[2]};
}

int BrickResidency::find(const BrickKey& key) const {
    const auto it = slot_of_.find(order_of(key));
    return it == slot_of_.end() ? -1 : it->second;
}

// The distinct bricks that levels (per level-0 brick) need, each once.
std::vector<BrickKey> BrickResidency::keys_for(const std::vector<int>& levels) const {
    std::vector<BrickKey> keys;
    std::set<KeyOrder> seen;
    for (std::int64_t b = 0; b < grid_.brick_count(); ++b) {
        if (levels[std::size_t(b)] == kNoBrick) continue;
        const BrickKey k = coarse_key(grid_, b, levels[std::size_t(b)]);
        if (seen.insert(order_of(k)).second) keys.push_back(k);
    }
    return keys;
}

// How many distinct bricks keys_for(levels) gives, without building them: one flag per brick of
// each level's grid (fit runs per frame while the view moves, over every level-0 brick).
int BrickResidency::key_count(const std::vector<int>& levels) const {
    const auto c = grid_.counts();
    std::vector<std::vector<bool>> seen(static_cast<std::size_t>(levels_));
    int n = 0;
    for (std::int64_t b = 0; b < grid_.brick_count(); ++b) {
        const int l = levels[std::size_t(b)];
        if (l == kNoBrick) continue;
        const auto i = grid_.unlinear(b);
        const std::int64_t nx = ((c[0] - 1) >> l) + 1, ny = ((c[1] - 1) >> l) + 1;
        const std::int64_t nz = ((c[2] - 1) >> l) + 1;
        auto& s = seen[std::size_t(l)];
        if (s.empty()) s.assign(std::size_t(nx * ny * nz), false);
        const std::size_t k = std::size_t(((i[2] >> l) * ny + (i[1] >> l)) * nx + (i[0] >> l));
        if (!s[k]) {
            s[k] = true;
            ++n;
        }
    }
    return n;
}

std::vector<int> BrickResidency::fit(const std::vector<int>& wanted) const {
    if (wanted.size() != shown_.size())
        throw std::invalid_argument("brick atlas: one wanted level per brick expected");
    std::vector<int> levels = wanted;
    for (int& l : levels)
        if (l != kNoBrick) l = std::clamp(l, 0, levels_ - 1);
    // Too many for the atlas: coarser everywhere, one level at a time.
    for (int floor = 1; key_count(levels) > slot_count() && floor < levels_; ++floor)
        for (int& l : levels)
            if (l != kNoBrick) l = std::max(l, floor);
    return levels;
}

std::vector<BrickUpload> BrickResidency::update(const std::vector<int>& wanted) {
    const std::vector<int> levels = fit(wanted);
    std::vector<BrickKey> keys = keys_for(levels);
    if (int(keys.size()) > slot_count()) keys.resize(std::size_t(slot_count()));  // the rest: empty
    ++clock_;
    std::vector<BrickUpload> uploads;
    std::vector<bool> keep(slot_.size(), false);
    std::vector<BrickKey> missing;
    for (const BrickKey& k : keys) {
        const int s = find(k);
        if (s < 0) {
            missing.push_back(k);
            continue;
        }
        keep[std::size_t(s)] = true;
        slot_[std::size_t(s)].last_use = clock_;
    }
    // Free slots first, then the least recently used of those not needed now.
    std::vector<int> order(slot_.size());
    for (std::size_t s = 0; s < order.size(); ++s) order[s] = int(s);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        const Slot &x = slot_[std::size_t(a)], &y = slot_[std::size_t(b)];
        if (x.used != y.used) return !x.used;
        return x.last_use < y.last_use;
    });
    std::size_t next = 0;
    for (const BrickKey& k : missing) {
        while (keep[std::size_t(order[next])]) ++next;
        Slot& s = slot_[std::size_t(order[next])];
        evictions_ += s.used;
        if (s.used) slot_of_.erase(order_of(s.key));
        s = {true, k, clock_};
        slot_of_[order_of(k)] = order[next];
        keep[std::size_t(order[next])] = true;
        uploads.push_back({k, order[next]});
    }
    for (std::int64_t b = 0; b < grid_.brick_count(); ++b) {
        const std::size_t i = std::size_t(b);
        const int s = levels[i] == kNoBrick ? -1 : find(coarse_key(grid_, b, levels[i]));
        shown_[i] = s < 0 ? kNoBrick : levels[i];
        const auto at = s < 0 ? std::array<int, 3>{0, 0, 0} : slot_position(s);
        for (int a = 0; a < 3; ++a) pages_[i * 4 + a] = std::uint16_t(at[a]);
        pages_[i * 4 + 3] = std::uint16_t(s < 0 ? 0 : levels[i] + 1);
    }
    return uploads;
}

}  // namespace volpaint
