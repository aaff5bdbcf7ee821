#pragma once
// What the user (or a stroke file) has painted: per voxel none, material or background, and the
// stroke that painted it last. Painted voxels become training samples.
#include <cstdint>
#include <vector>

#include "common/features/feature_spec.h"
#include "common/learning/sample_set.h"
#include "common/paint/strokes.h"
#include "common/volume/volume.h"

namespace volpaint {

class PaintLayer {
  public:
    PaintLayer() = default;
    explicit PaintLayer(Dims dims);

    const Dims& dims() const { return dims_; }
    // Paints (or, with Paint::None, erases) the stroke's disk; voxels outside are skipped.
    // Returns how many voxels it touched.
    std::int64_t apply(const Stroke& stroke, std::int32_t stroke_id);
    void apply_all(const std::vector<Stroke>& strokes);  // stroke ids are the indices
    void clear();

    Paint at(std::int64_t x, std::int64_t y, std::int64_t z) const {
        return static_cast<Paint>(paint_[index(x, y, z)]);
    }
    std::int32_t stroke_at(std::int64_t x, std::int64_t y, std::int64_t z) const {
        return stroke_[index(x, y, z)];
    }
    std::int64_t count(Paint paint) const;
    // The painted voxels' linear indices, ascending.
    std::vector<std::int64_t> painted() const;

  private:
    std::size_t index(std::int64_t x, std::int64_t y, std::int64_t z) const {
        return static_cast<std::size_t>((z * dims_.y + y) * dims_.x + x);
    }
    Dims dims_;
    std::vector<std::uint8_t> paint_;
    std::vector<std::int32_t> stroke_;
};

// Raw features (FeatureSpec order) of every painted voxel; group = the stroke that painted it.
SampleSet extract_samples(const Volume& volume, const FeatureSpec& spec, const PaintLayer& paint);

}  // namespace volpaint
