#pragma once
// The trainer's engine: a volume, its materials (the newest one trains, older ones are frozen),
// their paint, and the newest weights. The window and the headless mode are both views onto it,
// so tests drive the same code a user does. Used from one thread (the UI or headless loop);
// training runs on the TrainingLoop's own thread.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "common/features/feature_spec.h"
#include "common/features/normalisation.h"
#include "common/learning/network_trainer.h"
#include "common/learning/training_loop.h"
#include "common/learning/weight_set.h"
#include "common/paint/background_prior.h"
#include "common/paint/material.h"
#include "common/paint/material_palette.h"
#include "common/paint/paint_history.h"
#include "common/paint/paint_layer.h"
#include "common/paint/strokes.h"
#include "common/session/session.h"
#include "common/volume/volume.h"
#include "trainer/engine/engine_volume.h"

namespace volpaint {

struct PaintedMaterial {
    std::uint32_t id = 0;
    MaterialStyle style;
    bool frozen = false;
    PaintLayer paint;
    PaintHistory history;  // the strokes that made `paint`, as undoable actions
    const std::vector<Stroke>& strokes() const { return history.strokes(); }
    std::shared_ptr<const WeightSet> weights;  // frozen: final; live: refreshed from training
};

struct SlicePlane;

class Engine {
  public:
    Engine(EngineVolume volume, FeatureSpec spec, TrainingOptions options);
    Engine(std::shared_ptr<const Volume> volume, FeatureSpec spec, TrainingOptions options)
        : Engine(EngineVolume(std::move(volume)), std::move(spec), options) {}
    ~Engine();
    Engine(const Engine&) = delete;
    Engine& operator=(const Engine&) = delete;

    // The voxels, held whole or read in pieces (engine_volume.h).
    const EngineVolume& voxels() const { return volume_; }
    const Dims& dims() const { return volume_.dims(); }
    // The volume held whole; throws std::logic_error naming the file where it is read in pieces
    // (what needs it checks voxels().held() first and says why it cannot run).
    const Volume& volume() const { return volume_.volume(); }
    const FeatureSpec& spec() const { return spec_; }
    // The grey window slice views start from: the file's preset, else the 0.5 to 99.5
    // percentiles (display only; initial_window in common/volume/display_window.h), computed once.
    std::pair<float, float> display_range() const { return display_range_; }
    const TrainingOptions& options() const { return options_; }
    const std::vector<PaintedMaterial>& materials() const { return materials_; }
    const PaintedMaterial& live() const { return materials_.back(); }

    // Every material's colour, in order: what a new material's colour is picked against
    // (next_material_colour, common/paint/material_palette.h).
    std::vector<Rgb> colours() const;
    // Why add_material would refuse (the engine holds kMaxMaterials already), or "" when it
    // would not.
    std::string cannot_add_material() const;
    // Freezes the live material at its newest weights and starts a new, untrained one; throws
    // std::invalid_argument with cannot_add_material()'s reason, changing nothing, past the limit.
    void add_material(MaterialStyle style);
    void set_style(std::size_t material, MaterialStyle style);

    // Paint on the live material. Paint::None erases. A stroke costs its own voxels: samples
    // update for the voxels it changed and reach the training loop when the loop is next asked
    // (start_training, refresh_weights, status), so a stroke file of thousands of strokes is
    // handed over once. Training resumes from the current weights.
    // A user action (a click, or one drag) is undone as a whole; its strokes share one sample
    // group, so validation holds out actions, not neighbouring dabs of one drag.
    void paint(const Stroke& stroke) { paint(std::span(&stroke, 1), false); }
    // Paints dabs; with continue_action they join the last action (the next frames of a drag).
    void paint(std::span<const Stroke> strokes, bool continue_action);
    // Paints, one action each, only the strokes the live material does not hold yet (the same
    // axis, centre, radius and paint): a stroke file given again after a session restore adds
    // nothing twice. Returns how many it skipped.
    std::size_t paint_new(std::span<const Stroke> strokes);
    bool undo();
    bool redo();
    // The live material's samples as the loop gets them: extract_samples of its paint layer.
    // The live material's paint alone, and with the background prior's samples after it
    // (TrainingOptions): what the loop trains on.
    SampleSet painted_samples() const { return samples_.samples(); }
    SampleSet live_samples() const { return prior_.with_prior(samples_.samples()); }

    // Changing what the network sees or its size retrains the live material from scratch.
    void set_spec(FeatureSpec spec);
    void set_hidden(int hidden);
    // The background prior on (TrainingOptions' default margin) or off, for the live material;
    // its training goes on with the samples changed.
    void set_background_prior(bool on);
    bool background_prior() const { return options_.background_prior_margin >= 0; }
    // How many of the samples the loop holds came from the background prior.
    std::size_t prior_samples() const { return prior_samples_; }

    void start_training();
    void pause_training();
    bool training() const { return training_; }
    // Hands pending samples to the loop first; the loop takes them between steps, so after
    // pause_training() (which waits for that) the status counts every stroke painted.
    TrainingStatus status();

    // Picks up the newest live snapshot; returns true when it changed. Each change gets a new,
    // engine-wide increasing version, so renderers see versions rise across retrains.
    bool refresh_weights();
    // The newest weights of every material that has any (frozen first, live last).
    std::vector<WeightSet> weights() const;
    std::uint64_t version() const { return version_; }
    // Blocks until the live material has weights newer than `version`, or the timeout passes.
    bool wait_for_new_weights(std::uint64_t version, std::chrono::milliseconds timeout);

    // The session as it stands (strokes, looks, newest weights), and an engine rebuilt from one:
    // the same paint, the same weights, hence the same classification.
    Session to_session(const std::string& volume_path, const std::string& volume_hash) const;
    static std::unique_ptr<Engine> restore(EngineVolume volume, const Session& session);
    static std::unique_ptr<Engine> restore(std::shared_ptr<const Volume> volume,
                                           const Session& session) {
        return restore(EngineVolume(std::move(volume)), session);
    }

    // Probability of material `index` over the slice normal to `axis` (classify_slice layout),
    // or nothing when that material has no weights yet. Reads the plane where not held.
    bool classify_slice(std::size_t material, int axis, std::int64_t index,
                        std::span<float> out) const;
    // The same over a plane a slicer holds (slice_plane.h), at its picture_size: an overview
    // plane's probabilities are the overview's.
    bool classify_plane(std::size_t material, const SlicePlane& plane, std::span<float> out) const;
    // Probability of material `index` over the whole volume (it must have weights, and the
    // volume must be held: a volume read in pieces is classified by --apply, slab by slab).
    std::vector<float> classify_volume(std::size_t material) const;

  private:
    void check_fits_volume(const FeatureSpec& spec) const;  // throws naming the mismatch
    // Why painting `strokes` would pass kMaxStrokes or kMaxPaintedVoxels, or "".
    std::string over_limits(std::span<const Stroke> strokes) const;
    void restart_loop(const WeightSet* start_from = nullptr);
    void hand_over_samples();  // the live material's samples to the loop, if they changed
    // The voxels an undo or redo of the live material changed, to its samples; false when there
    // was nothing to step (no changes).
    bool resample(std::optional<std::span<const VoxelChange>> changes);

    EngineVolume volume_;
    std::pair<float, float> display_range_;
    FeatureSpec spec_;
    TrainingOptions options_;
    Normalisation normalisation_;
    std::vector<PaintedMaterial> materials_;
    std::shared_ptr<const WeightSet> seen_snapshot_;
    std::uint64_t version_ = 0;
    bool training_ = false;
    PaintSamples samples_;  // of the live material
    BackgroundPrior prior_;
    std::size_t prior_samples_ = 0;
    bool samples_changed_ = false;
    std::unique_ptr<TrainingLoop> loop_;
};

}  // namespace volpaint
