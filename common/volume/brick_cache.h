#pragma once
// A VoxelSource in front of another one that reads from disk (a mapped file, a TIFF stack, an
// HDF5 dataset): it keeps the bricks (brick_grid.h) it has read, up to a memory budget in bytes,
// dropping the least recently used first, and assembles any box from them, reading the bricks it
// lacks. A slicer moving through the volume asks for the bricks ahead of it (read_ahead), which a
// background thread loads while the slice on screen is drawn. Safe to use from several threads;
// two readers missing the same brick read it once. A source held wholly in memory needs no cache
// (open_cached_source in open_source.h puts none in front of it).
#include <array>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <list>
#include <memory>
#include <mutex>
#include <stop_token>
#include <thread>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "common/volume/brick_grid.h"
#include "common/volume/brick_memory.h"
#include "common/volume/voxel_source.h"

namespace volpaint {

struct BrickCacheStats {
    std::uint64_t resident_bytes = 0;  // never above the budget
    std::size_t resident_bricks = 0;
    std::uint64_t hits = 0, misses = 0;  // bricks a read found held, and read from the source
    std::uint64_t evictions = 0;
    std::uint64_t read_ahead_loads = 0;  // bricks the background thread read
};

struct BrickKeyHash {
    std::size_t operator()(const BrickKey& key) const;
};

class BrickCache final : public VoxelSource {
  public:
    // `budget_bytes`: the most the held bricks may take; a brick larger than it is read for each
    // read and never held.
    BrickCache(std::shared_ptr<const VoxelSource> source, std::uint64_t budget_bytes);
    ~BrickCache() override;

    const SourceLayout& layout() const override { return source_->layout(); }
    void read(int level, const VoxelBox& box, std::span<std::byte> out) const override;
    std::string name() const override { return source_->name(); }

    // Whether the brick is held now; reads nothing and counts as no use.
    bool resident(const BrickKey& key) const;
    // Queues for the background thread the bricks of the `depth` brick layers next to `box`
    // along `direction` (each component -1, 0 or +1: a slicer stepping towards +z gives
    // {0, 0, 1}); the bricks already held or past the level's edge are left out. Replaces what
    // an earlier call queued and was not read yet: the slicer has moved on.
    void read_ahead(int level, const VoxelBox& box, std::array<int, 3> direction,
                    int depth = 1) const;
    // Returns once the read-ahead queue is empty and no brick of it is being read.
    void wait_for_read_ahead() const;

    BrickCacheStats stats() const;
    std::uint64_t budget() const { return budget_; }
    const BrickGrid& grid(int level) const { return grids_.at(static_cast<std::size_t>(level)); }

  private:
    using Brick = std::shared_ptr<const BrickSlot>;
    struct Entry {
        Brick bytes;
        std::list<BrickKey>::iterator at;  // in lru_
    };

    Brick brick(const BrickKey& key) const;
    Brick load(const BrickKey& key) const;
    // Reads `key` with `lock` (on mutex_) released meanwhile, holds it and wakes the waiters;
    // rethrows what the read threw, leaving nothing marked loading.
    Brick load_and_hold(const BrickKey& key, std::unique_lock<std::mutex>& lock) const;
    void hold(const BrickKey& key, Brick bytes) const;  // under mutex_
    void copy_part(const BrickKey& key, std::span<const std::byte> bytes, const VoxelBox& box,
                   std::span<std::byte> out) const;
    void serve_read_ahead(std::stop_token stop) const;

    std::shared_ptr<const VoxelSource> source_;
    std::uint64_t budget_;
    std::vector<BrickGrid> grids_;
    std::size_t voxel_bytes_;
    std::shared_ptr<BrickMemory> memory_;  // before the bricks held in it

    mutable std::mutex mutex_;
    mutable std::condition_variable_any changed_;  // a load ended, or the queue changed
    mutable std::unordered_map<BrickKey, Entry, BrickKeyHash> held_;
    mutable std::list<BrickKey> lru_;  // most recently used first
    mutable std::unordered_set<BrickKey, BrickKeyHash> loading_;
    mutable std::deque<BrickKey> queue_;
    mutable int read_ahead_busy_ = 0;
    mutable BrickCacheStats stats_;
    // Last: stopped and joined before the members it uses go.
    std::jthread worker_;
};

}  // namespace volpaint
