#pragma once
// Per-thread buffers for classifying runs along x: planar, x-padded float copies of the rows a
// run's inputs read (widened from the volume's stored type through its ValueMap as they load), the
// gradient row, and for colour volumes a ring of de-interleaved planes.
#include <cstdint>
#include <vector>

#include "common/classify/plan.h"

namespace volpaint::detail {

constexpr int kPad = 2;  // x neighbours reach two voxels either side

class RowWorkspace {
  public:
    // With plane_cache, the colour rows of one block of y (set_block) are de-interleaved once per
    // plane into a ring of 5 planes (the z reach of 12 neighbours), for callers that walk z in
    // order within a block; otherwise rows are de-interleaved as they are read.
    RowWorkspace(const Plan& plan, const Volume& volume, bool plane_cache)
        : plan_(plan), volume_(volume), channels_(volume.channels()) {
        if (plane_cache && channels_ > 1) planes_.resize(kRing);
        const std::size_t width = volume.dims().x + 2 * kPad;
        rows_.assign(plan.rows.size() * channels_, std::vector<float>(width));
        views_.resize(rows_.size());
        gradient_.resize(volume.dims().x);
        inputs_.resize(plan.sources.size());
        b1_.resize(plan.hidden_padded);
    }

    // The rows [y0, y1) the next classify calls read, widened by the plan's y reach.
    void set_block(std::int64_t y0, std::int64_t y1);

    // Classifies voxels [x0, x1) of row (y, z) into out.
    void classify(std::int64_t y, std::int64_t z, std::int64_t x0, std::int64_t x1, float* out,
                  Kernel kernel);

  private:
    float* row(std::size_t slot, int c) { return rows_[slot * channels_ + c].data() + kPad; }
    // Where a slot's segment is read from: its buffer, or for scalar rows other than the centre
    // (never shifted along x) straight from the volume.
    const float* view(std::size_t slot, int c) const { return views_[slot * channels_ + c]; }

    // Row segment [x0 - kPad, x1 + kPad), clamped at the volume's x borders, planar.
    void load_row(std::size_t slot, std::int64_t y, std::int64_t z, std::int64_t x0,
                  std::int64_t x1);

    // The plane the ring takes in after this one is read from memory while the rows of this one
    // keep the FMA units busy: each row of the block prefetches its share of that plane's block.
    void prefetch_next_plane(std::int64_t y, std::int64_t z) const;

    // Row y of plane z, channel c, de-interleaved: from the ring, whose slot for z holds the
    // block's rows, filled on first use.
    const float* planar_row(std::int64_t y, std::int64_t z, int c);

    // Row (y, z) of a colour volume, widened to floats through the volume's map, in one loop over
    // all three channels with a constant stride, which the compiler turns into vector loads and
    // permutes; per-channel strided loops run scalar.
    void deinterleave_row(std::size_t slot, std::int64_t y, std::int64_t z, std::int64_t x0,
                          std::int64_t x1);

    void compute_gradient(std::int64_t count, Kernel kernel);

    const float* source(std::size_t s, std::int64_t x0);

    const Plan& plan_;
    const Volume& volume_;
    int channels_;
    std::vector<std::vector<float>> rows_;
    std::vector<const float*> views_;
    static constexpr std::size_t kRing = 5;
    std::vector<std::vector<float>> planes_;
    std::int64_t held_[kRing] = {-1, -1, -1, -1, -1};
    std::int64_t block_y0_ = 0, block_rows_ = 1, block_lo_ = 0, block_hi_ = 0;
    std::vector<float> gradient_;
    std::vector<const float*> inputs_;
    std::vector<float> b1_;
};

}  // namespace volpaint::detail
