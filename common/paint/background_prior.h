#pragma once
// What the unpainted volume says about a material: a voxel whose value lies far outside every
// value the material was painted on is not that material. A person paints a few drags on one to
// three slices; off those slices the paint says nothing, and a network left alone there decides
// by position and calls air or a scalp corner "material". The prior adds, as not-material
// samples, voxels drawn evenly from the whole volume whose value (per channel) lies outside the
// painted material's values widened by a margin; voxels near the material's values add nothing,
// so the prior never contradicts what the paint could mean.
#include <cstdint>
#include <vector>

#include "common/features/feature_spec.h"
#include "common/learning/sample_set.h"
#include "common/volume/volume.h"

namespace volpaint {

class BackgroundPrior {
  public:
    BackgroundPrior() = default;
    // Draws `pool` voxels evenly from `volume` and a quarter as many on its boundary (the same
    // ones each run), and extracts their features.
    // `margin` widens the material's painted values (their 2nd to 98th percentile, so a stray
    // dab in a sulcus does not stretch them) on each side, as a fraction of the volume's display
    // window (its 0.5 to 99.5 percentile width); < 0: no prior. The prior adds at most `share`
    // times as many samples as are painted from the even draw, and a third of that from the
    // boundary, so it never outweighs the paint near a structure's border.
    BackgroundPrior(const Volume& volume, const FeatureSpec& spec, float margin, float share,
                    int pool = 4096);

    // `painted` and, after it, the pool's voxels the prior calls not material, in group
    // kPriorGroup. Unchanged where the prior is off or nothing is painted material.
    // Appends to `painted` itself, so the painted rows are not copied.
    SampleSet with_prior(SampleSet painted) const;
    // The most samples with_prior adds: the pool's size.
    std::size_t max_added() const { return pool_.size(); }
    // How many of the pool `painted` would add.
    std::size_t added(const SampleSet& painted) const;

    static constexpr std::int32_t kPriorGroup = -2;  // not a stroke

  private:
    std::vector<bool> outside_material(const SampleSet& painted) const;
    // The pool's rows `painted` gets, in order.
    std::vector<std::size_t> chosen(const SampleSet& painted) const;

    float margin_ = -1.0f;
    float share_ = 0;
    SampleSet pool_;
    std::size_t even_ = 0;           // the pool's evenly drawn voxels; the boundary's follow
    std::vector<int> value_inputs_;  // per channel, the index of its own (centre) tap
    float window_ = 0;               // the volume's display window width
};

}  // namespace volpaint
