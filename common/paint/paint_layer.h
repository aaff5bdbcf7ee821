#pragma once
// What the user (or a stroke file) has painted: per voxel none, material or background, and the
// stroke that painted it last. Painted voxels become training samples.
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/features/feature_spec.h"
#include "common/learning/sample_set.h"
#include "common/paint/paint_limits.h"
#include "common/paint/strokes.h"
#include "common/volume/volume.h"
#include "common/volume/voxel_source.h"

namespace volpaint {

// One voxel a stroke changed, and what it held before: enough to undo the stroke and to update
// the samples of only the voxels it touched.
struct VoxelChange {
    std::int64_t index = 0;  // linear, x fastest
    Paint paint = Paint::None;
    std::int32_t stroke = -1;
};

// Sparse: paint is held in blocks of 8^3 voxels, made when a stroke first touches one and freed
// when its last voxel is erased, so a layer costs what was painted, not what the volume holds (a
// 2048^3 volume's dense layer would be 43 GB). A block holds its voxels densely (5 bytes each):
// a thin stroke wastes at most 8 times its own voxels, and paint that fills the volume costs what
// a dense layer would.
class PaintLayer {
  public:
    PaintLayer() = default;
    explicit PaintLayer(Dims dims);
    const Dims& dims() const { return dims_; }
    // Paints (or, with Paint::None, erases) the stroke's disk; voxels outside are skipped.
    // Returns how many voxels it touched.
    std::int64_t apply(const Stroke& stroke, std::int32_t stroke_id);
    // The same, appending each voxel whose paint or stroke changed (with its old state) to
    // `changes`; voxels that already held this paint and stroke are not listed.
    std::int64_t apply(const Stroke& stroke, std::int32_t stroke_id,
                       std::vector<VoxelChange>& changes);
    // Puts back what `changes` recorded, newest first: undoes the strokes that made them.
    void revert(std::span<const VoxelChange> changes);
    void apply_all(const std::vector<Stroke>& strokes);  // stroke ids are the indices
    void clear();
    Paint at(std::int64_t x, std::int64_t y, std::int64_t z) const { return at(linear(x, y, z)); }
    Paint at(std::int64_t linear) const;
    std::int32_t stroke_at(std::int64_t linear) const;
    std::int32_t stroke_at(std::int64_t x, std::int64_t y, std::int64_t z) const {
        return stroke_at(linear(x, y, z));
    }
    std::int64_t count(Paint paint) const;
    // How many voxels of the stroke's disk hold no paint yet: at most what painting it adds.
    std::int64_t unpainted(const Stroke& stroke) const;
    // The painted voxels' linear indices, ascending.
    std::vector<std::int64_t> painted() const;
    // The painted voxels of the plane normal to `axis` at `index`, linear, ascending: what a
    // slice view tints, found without visiting the plane's unpainted voxels.
    std::vector<std::int64_t> painted_on_plane(int axis, std::int64_t index) const;

  private:
    struct Cell {
        Paint paint = Paint::None;
        std::int32_t stroke = -1;
    };
    static constexpr std::int64_t kBlockEdge = 8, kBlockVoxels = 512;
    struct Block {
        std::array<Paint, kBlockVoxels> paint{};
        std::array<std::int32_t, kBlockVoxels> stroke;
        std::int32_t painted = 0;
        Block() { stroke.fill(-1); }
    };
    template <class OnVoxel>
    std::int64_t for_each_voxel(const Stroke& stroke, OnVoxel on_voxel) const;
    std::int64_t linear(std::int64_t x, std::int64_t y, std::int64_t z) const {
        return (z * dims_.y + y) * dims_.x + x;
    }
    // A voxel's block (x fastest over the grid of blocks) and its place in it.
    std::pair<std::int64_t, int> block_of(std::int64_t linear) const;
    std::int64_t voxel_of(std::int64_t block, int at) const;  // the inverse
    void set(std::int64_t linear, Paint paint, std::int32_t stroke);
    Cell cell(std::int64_t linear) const;

    Dims dims_;
    std::array<std::int64_t, 3> blocks_{};                            // blocks along x, y, z
    std::unordered_map<std::int64_t, std::unique_ptr<Block>> cells_;  // blocks holding paint
    std::array<std::int64_t, 3> painted_count_{};  // per Paint value (None unused)
};

// How many voxels `strokes` leave painted on an empty layer of `dims`, counted on a layer of its
// own (no samples): what a stroke file or a session would cost, found before
// painting them.
std::int64_t painted_voxel_count(std::span<const Stroke> strokes, Dims dims);

// The linear indices (x fastest) of the voxels `stroke`'s disk covers on a volume of `dims`, in
// the order apply() paints them.
std::vector<std::int64_t> stroke_voxels(const Stroke& stroke, Dims dims);

// Raw features (FeatureSpec order) of every painted voxel; group = the stroke that painted it.
SampleSet extract_samples(const Volume& volume, const FeatureSpec& spec, const PaintLayer& paint);

// extract_samples kept up to date stroke by stroke: update() costs what the changed voxels cost
// (features are computed once per newly painted voxel), so painting stays proportional to the
// paint, not to the volume times the strokes. samples() equals extract_samples() of the layer:
// the same rows in the same (ascending voxel) order, so training does not depend on how the
// paint came about (painted, undone, restored).
class PaintSamples {
  public:
    PaintSamples() = default;
    // Holds `volume` by reference: it must outlive this object.
    PaintSamples(const Volume& volume, const FeatureSpec& spec);
    // For a volume too big to hold: newly painted voxels get their features from windows read
    // around them (volume_window.h), one per brick they fall in, so a stroke reads the bricks
    // under the brush and the features' reach, and the rows equal the whole volume's bit for bit.
    // Holds `source` by reference: it must outlive this object.
    PaintSamples(const VoxelSource& source, const FeatureSpec& spec);

    // Brings the samples of the voxels in `changes` in line with `paint` (what it holds now).
    void update(const PaintLayer& paint, std::span<const VoxelChange> changes);
    // Every painted voxel of `paint` from scratch.
    void rebuild(const PaintLayer& paint);
    std::size_t size() const { return slot_of_.size(); }
    // With room reserved for `spare_rows` more (the background prior's), so appending them
    // does not reallocate, and copy, every row.
    SampleSet samples(std::size_t spare_rows = 0) const;

  private:
    // Gives a slot to each voxel of `voxels` not held yet; returns the slots that need features.
    void set(std::int64_t voxel, Paint paint, std::int32_t stroke,
             std::vector<std::pair<std::int64_t, std::uint32_t>>& fresh);
    void remove(std::int64_t voxel);
    // Features of newly painted voxels (voxel, slot), from the volume or from windows.
    void extract(std::vector<std::pair<std::int64_t, std::uint32_t>>& fresh);
    void extract_from_windows(std::span<const std::pair<std::int64_t, std::uint32_t>> fresh);
    Dims dims() const;
    std::span<float> row(std::uint32_t slot);
    std::span<const float> row(std::uint32_t slot) const;

    const Volume* volume_ = nullptr;
    const VoxelSource* source_ = nullptr;  // where volume_ is null
    std::vector<FeatureInput> inputs_;
    // voxel -> row; hashed, not ordered: a tree's cache misses per stroke cost more than one
    // sort per hand-over.
    std::unordered_map<std::int64_t, std::uint32_t> slot_of_;
    // slot x inputs, raw features, in blocks of kBlockRows rows: growing one vector would
    // double its capacity (up to twice the rows' memory) and copy every row when it does.
    static constexpr std::size_t kBlockRows = 1 << 16;
    std::vector<std::vector<float>> row_blocks_;
    std::vector<std::uint8_t> labels_;       // per slot
    std::vector<std::int32_t> groups_;       // per slot
    std::vector<std::uint32_t> free_slots_;  // rows of erased voxels, reused first
    // samples()'s order: (voxel, slot) ascending, and the newly painted not merged in yet.
    const std::vector<std::pair<std::int64_t, std::uint32_t>>& ascending() const;
    mutable std::vector<std::pair<std::int64_t, std::uint32_t>> sorted_, unsorted_;
    mutable bool order_stale_ = false;
};

}  // namespace volpaint
