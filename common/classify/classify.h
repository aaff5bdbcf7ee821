#pragma once
// CPU classification with a WeightSet: whole volumes (multi-threaded over z, vectorised along x
// rows: AVX-512 where the CPU has it, AVX2 otherwise) and single slices. Only the features the
// spec enables are computed. The renderer bakes frozen materials with this; the trainer shows
// slices with it.
#include <cstdint>
#include <span>
#include <string>

#include "common/features/feature_spec.h"
#include "common/learning/weight_set.h"
#include "common/volume/volume.h"

namespace volpaint {

enum class Kernel { Best, Avx2, Avx512 };

struct ClassifyOptions {
    int threads = 0;  // 0: one per hardware thread
    Kernel kernel = Kernel::Best;
};

// The kernel `Best` resolves to on this CPU: "avx512" or "avx2".
std::string best_kernel_name();

// out[i] = probability of material at voxel i (Volume index order, one value per voxel), within
// 1e-4 of classify_volume_reference for finite voxels. load_volume replaces NaN and Inf; a NaN
// voxel left in a Volume gives its neighbourhood an unspecified value (NaN, or 0 as a byte).
// Throws std::invalid_argument naming the mismatch when the spec, weights, volume and output
// disagree.
void classify_volume(const Volume& volume, const FeatureSpec& spec, const WeightSet& weights,
                     std::span<float> out, const ClassifyOptions& options = {});
// The same, as round(255 * probability).
void classify_volume(const Volume& volume, const FeatureSpec& spec, const WeightSet& weights,
                     std::span<std::uint8_t> out, const ClassifyOptions& options = {});

// Planes z in [first, last) only, out[((z - first) * Y + y) * X + x]: how the renderer bakes a
// large volume slab by slab without a full-size copy of its probabilities.
void classify_planes(const Volume& volume, const FeatureSpec& spec, const WeightSet& weights,
                     std::int64_t first, std::int64_t last, std::span<float> out,
                     const ClassifyOptions& options = {});

// The slice normal to `axis` at `index`. out holds the slice's two in-plane axes in increasing
// axis order, the lower axis fastest: axis 2 gives x + X*y, axis 1 x + X*z, axis 0 y + Y*z
// (slice_geometry.h maps between the two).
void classify_slice(const Volume& volume, const FeatureSpec& spec, const WeightSet& weights,
                    int axis, std::int64_t index, std::span<float> out,
                    const ClassifyOptions& options = {});
void classify_slice(const Volume& volume, const FeatureSpec& spec, const WeightSet& weights,
                    int axis, std::int64_t index, std::span<std::uint8_t> out,
                    const ClassifyOptions& options = {});

// The plain scalar reference every fast path is tested against: extract_features and
// WeightSet::evaluate per voxel, one thread.
void classify_volume_reference(const Volume& volume, const FeatureSpec& spec,
                               const WeightSet& weights, std::span<float> out);

// Written as two selects (NaN -> 0) so a loop over a row vectorises to max, min and converts.
inline std::uint8_t probability_to_byte(float p) {
    float c = p > 0.0f ? p : 0.0f;
    c = c < 1.0f ? c : 1.0f;
    return static_cast<std::uint8_t>(static_cast<int>(c * 255.0f + 0.5f));
}

}  // namespace volpaint
