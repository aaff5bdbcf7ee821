#pragma once
// Synthetic volumes with ground truth, deterministic by seed (the same bits on every machine),
// built so that the value alone cannot separate the target: they test what the extra features buy.
#include <cstdint>

#include "common/volume/volume.h"

namespace volpaint {

struct Phantom {
    Volume volume;
    LabelVolume truth;  // 1 = the target material
};

// A head, size^3 voxels at 1 mm: a "brain" ellipsoid with a smooth blotchy texture, wrapped by a
// shell of the same value range but speckled (uncorrelated) texture, a thin bright skull, a scalp,
// and a noisy dark background. Truth = brain. Values are uint8-like (0..255), datatype uint8.
Phantom make_head_phantom(int size, std::uint64_t seed);

// A colour volume (3 channels, 0..255): a target ellipsoid and a distractor ellipsoid of the same
// mean colour, one smooth, one speckled, on opposite sides, in pale "ice". Truth = target.
Phantom make_rgb_phantom(int size, std::uint64_t seed);

}  // namespace volpaint
