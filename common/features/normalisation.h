#pragma once
// Per-feature affine normalisation, normalised = (raw - offset) * scale, chosen from the volume's
// own statistics so that uint8 MRI, int16 CT, and float data of any magnitude (1e-6 ... 1e30) all
// reach the network as values of order one. Exported weights fold it into layer 1.
#include <cstdint>
#include <span>
#include <vector>

#include "common/features/feature_spec.h"
#include "common/volume/volume.h"

namespace volpaint {

struct Normalisation {
    std::vector<float> offset;
    std::vector<float> scale;

    int size() const { return static_cast<int>(offset.size()); }
    static Normalisation identity(int inputs);
    // Writes (raw - offset) * scale, in double so extreme raw values do not overflow; a
    // non-finite raw value (a NaN voxel) becomes 0, the feature's mean.
    void apply(std::span<const float> raw, std::span<float> out) const;
    bool operator==(const Normalisation&) const = default;
};

// Mean and standard deviation of every feature over a deterministic lattice of at most
// max_voxels voxels, accumulated in double and ignoring non-finite values. A feature with zero
// spread (a constant volume, a 1-voxel-thick axis) gets scale 1 / max(|mean|, 1) so it stays
// finite and of order one.
Normalisation normalisation_from_volume(const Volume& volume, const FeatureSpec& spec,
                                        std::int64_t max_voxels = 1 << 16);

// The same statistics over rows of raw sample features (count x inputs, row-major).
Normalisation normalisation_from_samples(std::span<const float> features, int inputs);

}  // namespace volpaint
