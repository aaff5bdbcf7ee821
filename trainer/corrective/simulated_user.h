#pragma once
// A simulated user of the corrective loop (the paper's figures 6 to 8): looks at the classified
// slices, paints where they are wrong, and lets training go on. Two users: one who sees the
// errors (the ground truth tells where), and one who follows the trainer's suggestions and
// consults the ground truth only for the label of what it paints. Both paint disks clipped to
// voxels of the disk's true class, so they never paint a wrong label.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/paint/strokes.h"
#include "common/volume/volume.h"
#include "trainer/corrective/suggester.h"

namespace volpaint {

class Engine;

enum class SimulatedUserKind { Errors, Suggestions };

// "errors" or "suggestions"; throws std::invalid_argument naming the choices.
SimulatedUserKind simulated_user_from_string(const std::string& name);

struct SimulatedUserOptions {
    SimulatedUserKind kind = SimulatedUserKind::Errors;
    int disks_per_slice = 4;  // on each of the round's 3 slices (one per axis)
    double disk_radius = 4;
    // The error-following user drags instead of clicking: through each wrong region's deepest
    // pixel, the longest straight run of the region, dabs half a brush apart, one action a drag.
    bool drags = false;
};

// The voxels of `disk` whose true class (truth > 0: material) is the disk's paint, one radius-0
// stroke each, in the disk's order.
std::vector<Stroke> clip_to_truth(const Stroke& disk, const LabelVolume& truth);

// The error-following user's disks for one round. Per axis, the slice through the structure's
// bounding box with the most wrongly classified voxels (p >= 0.5 against truth); on it, the
// largest connected regions of false positives (painted background) and false negatives
// (painted material), a disk at the point of each farthest from its border. Not yet clipped.
std::vector<Stroke> disks_at_errors(std::span<const float> p, const LabelVolume& truth,
                                    const SimulatedUserOptions& options);

// The error-following user's drags (options.drags) for one round: the regions of
// disks_at_errors, each painted as a drag along the region's longest straight run through its
// deepest pixel (8 directions; dabs max(0.5, radius / 2) apart, the trainer window's spacing).
// Not yet clipped.
std::vector<std::vector<Stroke>> drags_at_errors(std::span<const float> p, const LabelVolume& truth,
                                                 const SimulatedUserOptions& options);

// The suggestion-following user's disks: one at each suggestion, its paint the true class of
// the suggested voxel (the only thing it asks the ground truth). Not yet clipped.
std::vector<Stroke> disks_at_suggestions(std::span<const Suggestion> suggestions,
                                         const LabelVolume& truth,
                                         const SimulatedUserOptions& options);

struct RoundPainted {
    int disks = 0;
    std::int64_t voxels = 0;
    std::array<std::int64_t, 3> slices{-1, -1, -1};  // per axis, the slice painted (-1: none)
};

class SimulatedUser {
  public:
    // `truth` must outlive the user and lie on the engine's volume grid.
    SimulatedUser(const Engine& engine, const LabelVolume& truth, SimulatedUserOptions options);

    // Looks at the live material's classification and paints one round on it, one action per
    // disk; training goes on from the current weights. The live material must have weights.
    RoundPainted paint_round(Engine& engine);

  private:
    const LabelVolume& truth_;
    SimulatedUserOptions options_;
    std::optional<Suggester> suggester_;  // the suggestion-following user only
};

}  // namespace volpaint
