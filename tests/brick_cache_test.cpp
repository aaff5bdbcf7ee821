// The brick cache: least recently used bricks go first, the budget is never passed, read-ahead
// loads the bricks next along a slicer's direction, any box assembled from bricks equals the
// source's own read of it, and several readers at once get correct data.
#include <atomic>
#include <cstring>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "common/volume/brick_cache.h"
#include "common/volume/in_memory_source.h"
#include "common/volume/read_values.h"

namespace volpaint {
namespace {

// A float volume whose every voxel holds its own index: any misplaced byte shows.
std::shared_ptr<const InMemorySource> index_source(Dims dims) {
    auto v = std::make_shared<Volume>(dims, 1, Spacing{});
    for (std::size_t i = 0; i < v->floats().size(); ++i) v->floats()[i] = static_cast<float>(i);
    return std::make_shared<InMemorySource>(std::move(v));
}

// Counts the reads that reach the source behind the cache.
class CountingSource final : public VoxelSource {
  public:
    explicit CountingSource(std::shared_ptr<const VoxelSource> inner) : inner_(std::move(inner)) {}
    const SourceLayout& layout() const override { return inner_->layout(); }
    void read(int level, const VoxelBox& box, std::span<std::byte> out) const override {
        ++reads;
        inner_->read(level, box, out);
    }
    std::string name() const override { return inner_->name(); }
    mutable std::atomic<int> reads{0};

  private:
    std::shared_ptr<const VoxelSource> inner_;
};

constexpr std::uint64_t kFullBrick = std::uint64_t{64 * 64 * 64} * sizeof(float);

std::vector<std::byte> direct(const VoxelSource& source, const VoxelBox& box) {
    std::vector<std::byte> out(static_cast<std::size_t>(box.count()) *
                               voxel_bytes(source.layout()));
    source.read(0, box, out);
    return out;
}

VoxelBox brick_box(std::int64_t x, std::int64_t y, std::int64_t z) {
    return {{x * 64, y * 64, z * 64}, {x * 64 + 64, y * 64 + 64, z * 64 + 64}};
}

TEST(BrickCache, EvictsTheLeastRecentlyUsedBrick) {
    const auto source = index_source({192, 128, 64});
    const BrickCache cache(source, 2 * kFullBrick);
    const BrickKey a{0, {0, 0, 0}}, b{0, {1, 0, 0}}, c{0, {0, 1, 0}};
    direct(cache, brick_box(0, 0, 0));
    direct(cache, brick_box(1, 0, 0));
    direct(cache, brick_box(0, 0, 0));  // a is now the most recent
    EXPECT_TRUE(cache.resident(a));
    EXPECT_TRUE(cache.resident(b));
    direct(cache, brick_box(0, 1, 0));  // evicts b, the least recent
    EXPECT_TRUE(cache.resident(a));
    EXPECT_FALSE(cache.resident(b));
    EXPECT_TRUE(cache.resident(c));
    const BrickCacheStats s = cache.stats();
    EXPECT_EQ(s.misses, 3u);
    EXPECT_EQ(s.hits, 1u);
    EXPECT_EQ(s.evictions, 1u);
    EXPECT_EQ(s.resident_bricks, 2u);
    EXPECT_EQ(s.resident_bytes, 2 * kFullBrick);
}

TEST(BrickCache, ResidentReadsNothingAndCountsNoUse) {
    const auto counting = std::make_shared<CountingSource>(index_source({128, 64, 64}));
    const BrickCache cache(counting, 4 * kFullBrick);
    EXPECT_FALSE(cache.resident({0, {0, 0, 0}}));
    EXPECT_EQ(counting->reads, 0);
    direct(cache, {{3, 4, 5}, {10, 11, 12}});
    direct(cache, {{20, 4, 5}, {30, 11, 12}});
    EXPECT_EQ(counting->reads, 1);  // the second read hit the brick the first loaded
    EXPECT_TRUE(cache.resident({0, {0, 0, 0}}));
    EXPECT_EQ(cache.stats().hits, 1u);
}

TEST(BrickCache, NeverHoldsMoreThanItsBudget) {
    const auto source = index_source({200, 150, 130});  // bricks cut short at every far edge
    const std::uint64_t budget = 3 * kFullBrick + 12345;
    const BrickCache cache(source, budget);
    std::mt19937 rng(7);
    for (int i = 0; i < 60; ++i) {
        VoxelBox box;
        for (int a = 0; a < 3; ++a) {
            const std::int64_t edge = a == 0 ? 200 : a == 1 ? 150 : 130;
            const std::int64_t lo = std::uniform_int_distribution<std::int64_t>(0, edge - 1)(rng);
            box.lo[a] = lo;
            box.hi[a] = std::min(edge, lo + 1 + std::int64_t(rng() % 70));
        }
        EXPECT_EQ(direct(cache, box), direct(*source, box));
        const BrickCacheStats s = cache.stats();
        ASSERT_LE(s.resident_bytes, budget);
    }
    EXPECT_GT(cache.stats().evictions, 0u);
}

TEST(BrickCache, ABudgetBelowOneBrickPassesReadsThrough) {
    const auto source = index_source({70, 70, 70});
    const BrickCache cache(source, 100);  // below even the 6^3 corner brick
    const VoxelBox box{{5, 6, 7}, {69, 70, 66}};
    EXPECT_EQ(direct(cache, box), direct(*source, box));
    EXPECT_EQ(cache.stats().resident_bytes, 0u);
}

TEST(BrickCache, BoxesCrossingBricksEqualTheSourcesRead) {
    const auto source = index_source({150, 140, 130});
    const BrickCache cache(source, 64 * kFullBrick);
    for (const VoxelBox& box :
         {VoxelBox{{0, 0, 0}, {150, 140, 130}}, VoxelBox{{63, 63, 63}, {65, 65, 65}},
          VoxelBox{{10, 60, 0}, {140, 61, 130}},    // an xz slice
          VoxelBox{{100, 0, 0}, {101, 140, 130}},   // a yz slice
          VoxelBox{{1, 2, 127}, {149, 139, 128}}})  // an xy slice
        EXPECT_EQ(direct(cache, box), direct(*source, box));
    std::vector<float> values(150 * 140);
    read_values(cache, 0, {{0, 0, 77}, {150, 140, 78}}, values);
    EXPECT_EQ(values[0], float(77 * 150 * 140));
    EXPECT_EQ(values.back(), float(77 * 150 * 140 + 150 * 140 - 1));
}

// A slicer on plane z = 10 stepping towards +z: the next layer of bricks is loaded in the
// background, the one after it not (depth 1), and a later read of them is all hits.
TEST(BrickCache, ReadAheadLoadsTheNextBricksAlongTheDirection) {
    const auto counting = std::make_shared<CountingSource>(index_source({130, 70, 200}));
    const BrickCache cache(counting, 64 * kFullBrick);
    const VoxelBox slice{{0, 0, 10}, {130, 70, 11}};
    direct(cache, slice);
    cache.read_ahead(0, slice, {0, 0, 1});
    cache.wait_for_read_ahead();
    for (std::int64_t y = 0; y < 2; ++y)
        for (std::int64_t x = 0; x < 3; ++x) {
            EXPECT_TRUE(cache.resident({0, {x, y, 0}}));
            EXPECT_TRUE(cache.resident({0, {x, y, 1}}));
            EXPECT_FALSE(cache.resident({0, {x, y, 2}}));
        }
    EXPECT_EQ(cache.stats().read_ahead_loads, 6u);
    const int before = counting->reads;
    const VoxelBox next{{0, 0, 70}, {130, 70, 71}};
    EXPECT_EQ(direct(cache, next), direct(*counting, next));
    EXPECT_EQ(counting->reads, before + 1);  // only the direct read above reached the source
    // Towards -x from the last column of bricks, two layers deep.
    const VoxelBox column{{129, 0, 0}, {130, 70, 64}};
    cache.read_ahead(0, column, {-1, 0, 0}, 2);
    cache.wait_for_read_ahead();
    EXPECT_TRUE(cache.resident({0, {1, 0, 0}}));
    EXPECT_TRUE(cache.resident({0, {0, 1, 0}}));
}

TEST(BrickCache, ConcurrentReadersGetCorrectData) {
    const auto source = index_source({190, 170, 150});
    const BrickCache cache(source, 6 * kFullBrick);  // small: bricks are evicted under the readers
    std::atomic<int> wrong{0};
    std::vector<std::thread> readers;
    for (int t = 0; t < 4; ++t)
        readers.emplace_back([&, t] {
            std::mt19937 rng(100 + t);
            for (int i = 0; i < 40; ++i) {
                const std::int64_t z = std::int64_t(rng() % 150);
                const VoxelBox box{{std::int64_t(rng() % 100), 0, z},
                                   {190, std::int64_t(1 + rng() % 170),
                                    std::min<std::int64_t>(150, z + 1 + rng() % 40)}};
                if (i % 5 == 0) cache.read_ahead(0, box, {0, 0, t % 2 ? 1 : -1});
                if (direct(cache, box) != direct(*source, box)) ++wrong;
            }
        });
    for (auto& r : readers) r.join();
    EXPECT_EQ(wrong, 0);
    EXPECT_LE(cache.stats().resident_bytes, 6 * kFullBrick);
}

// A box outside the level (as a peer might ask for) or an output of the wrong size is refused
// before any byte is touched, by the cache and by the source alike.
TEST(BrickCache, BoxesOutsideTheLevelAreRefused) {
    const auto source = index_source({70, 60, 50});
    const BrickCache cache(source, 4 * kFullBrick);
    std::vector<std::byte> out(8 * sizeof(float));
    for (const VoxelSource* s :
         {static_cast<const VoxelSource*>(&cache), static_cast<const VoxelSource*>(source.get())}) {
        EXPECT_THROW(s->read(0, {{69, 0, 0}, {71, 2, 2}}, out), std::out_of_range);
        EXPECT_THROW(s->read(0, {{-1, 0, 0}, {1, 2, 2}}, out), std::out_of_range);
        EXPECT_THROW(s->read(1, {{0, 0, 0}, {2, 2, 2}}, out), std::out_of_range);
        EXPECT_THROW(s->read(0, {{0, 0, 0}, {2, 2, 1}}, out), std::invalid_argument);
    }
    EXPECT_THROW(cache.read_ahead(0, {{0, 0, 0}, {80, 1, 1}}, {0, 0, 1}), std::out_of_range);
}

TEST(BrickCache, StopsCleanlyWithReadAheadQueued) {
    const auto source = index_source({256, 256, 256});
    {
        const BrickCache cache(source, 8 * kFullBrick);
        cache.read_ahead(0, {{0, 0, 0}, {256, 256, 1}}, {0, 0, 1}, 3);
    }  // the destructor stops the thread between bricks; nothing hangs or crashes
}

}  // namespace
}  // namespace volpaint
