#pragma once
// Training one material's network on painted samples, one short mini-batch step at a time, so a
// caller (TrainingLoop, a benchmark, a test) decides when to stop. Samples can be replaced at any
// time: training resumes from the current weights. Divergence (a non-finite or exploding loss)
// restores the last good weights and shrinks the step.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "common/base/random.h"
#include "common/features/feature_spec.h"
#include "common/features/normalisation.h"
#include "common/learning/network.h"
#include "common/learning/optimiser.h"
#include "common/learning/sample_set.h"
#include "common/learning/weight_set.h"

namespace volpaint {

struct TrainingOptions {
    // Defaults measured on the Colin27 brain strokes (tests/bench/error_vs_time_bench.cpp); noise
    // and weight decay on the whole corpus of structures (scripts/bench.sh corpus, docs/corpus.md).
    // 8 hidden units: on the 32-input default as good as 16 on the corpus (K20 mean 0.602
    // against 0.597 at 3 s, brain 0.921 against 0.923), and the live shader's first layer is half
    // the multiply-adds (256, against 224 for the 14-input network with 16 of before).
    int hidden = 8;
    OptimiserKind optimiser = OptimiserKind::Adam;
    float learning_rate = 0.01f;  // a sound default for Adam; SGD wants about 0.1
    float momentum = 0.9f;        // SGD only
    int batch_size = 128;
    bool class_balance = true;  // weight classes equally whatever their paint counts
    // L2 on weights (not biases), per step. With the 14 inputs of before, 1e-3 underfit the
    // corpus's structures (mean Dice 0.49 against 0.55 at 1e-4); with the 32-input default
    // (position encodings) 1e-3 wins: K20 mean 0.597 against 0.560 at 3 s, brain 0.923 against
    // 0.916, and less fall after the first second (scripts/bench.sh corpus).
    float weight_decay = 1e-3f;
    // Gaussian noise (in normalised units) added to training inputs, per input group: intensity
    // inputs (taps, gradient) and position inputs (position, its square, its encodings). Noise on
    // position blurs every position-defined boundary (at 0.3: corpus mean Dice 0.38).
    float input_noise = 0.3f;
    float position_noise = 0.0f;
    // Jitter of the painted voxel's position itself, in normalised position units (a fraction
    // of each axis): every position input of the axis (position, its square, its sin/cos
    // encodings) is recomputed from the jittered coordinate, so they move together, where
    // position_noise moves each on its own. Needs the spec's plain position inputs; 0: off.
    // 0.01 (about 2 voxels at 181) with no position noise wins the corpus: K20 mean 0.615
    // against 0.602 and 0.592 for position noise 0.15 (network seeds 1 and 2; thalamus 0.76
    // against 0.72, brain 0.917 against 0.921); 0.02 ties, 0.04 blurs (0.497).
    float position_jitter = 0.01f;
    // The position box (common/features/position_box.h): exported weights clamp every voxel's
    // position into the painted samples' bounding box widened by this much on each side, in
    // normalised position units, so the network never extrapolates position past the paint.
    // Needs the spec's plain position inputs (where the samples' coordinates are); < 0: off.
    // Off by default: on the drags corpus it ties on Dice (mean 0.243 at margins 0 to 0.1 and
    // off) and calls more of the air material (0.043 to 0.047 of it, against 0.037 off), and the
    // scalp's corner wedges of scripts/run.sh's scene stay (scripts/bench.sh run_scene).
    float position_box_margin = -1.0f;
    // The background prior (common/paint/background_prior.h): voxels drawn from the whole volume
    // whose value lies this far (a fraction of the display window) outside the material's painted
    // values train as not material, so what no paint reaches is decided by value, not by
    // position alone; < 0: off. Applied by whoever builds the samples (the engine, the benches).
    // At most `share` times as many prior samples as painted ones (and a third of that from the
    // box's boundary). Margin 0.05 and share 0.15 win both corpora together (scripts/bench.sh
    // corpus, docs/corpus.md): drags mean 0.318 against 0.241 off, the brain 0.850 against 0.770,
    // the air called material 0.0003 against 0.039; disks K20 0.639 against 0.614 with no task
    // 0.02 below. A wider margin lets air through (0.2: 0.008), a larger share costs the deep
    // grey nuclei on disks (0.25: thalamus -0.022).
    float background_prior_margin = 0.05f;
    float background_prior_share = 0.15f;
    // Exported and scored weights are an exponential moving average of the iterates (Polyak
    // averaging) over about this many steps; 0 exports the raw iterate.
    int average_steps = 300;
    std::uint64_t seed = 1;
    bool operator==(const TrainingOptions&) const = default;
};

// Every field by name; the optimiser as "sgd" or "adam".
void to_json(nlohmann::json& j, const TrainingOptions& options);
// Throws std::invalid_argument naming the missing or bad field.
void from_json(const nlohmann::json& j, TrainingOptions& options);

// Scores on a sample set: balanced = mean over the two classes of the per-class mean.
struct SampleScore {
    double loss = 0;            // balanced cross-entropy
    double error = 0;           // fraction of samples misclassified (p >= 0.5 is material)
    double balanced_error = 0;  // mean of the per-class error rates
};

class NetworkTrainer {
  public:
    // Inputs in spec.inputs() order; the spec says which get position_noise.
    NetworkTrainer(const FeatureSpec& spec, Normalisation normalisation, TrainingOptions options);
    // Raw inputs of no spec: every input is an intensity input (input_noise).
    NetworkTrainer(int inputs, Normalisation normalisation, TrainingOptions options);
    // One flag per input: true for position inputs (position_noise), false for intensity ones.
    NetworkTrainer(std::vector<bool> is_position, Normalisation normalisation,
                   TrainingOptions options);

    // Replaces the samples; the weights stay, so training continues from where it was. The
    // second takes the samples' memory over instead of copying it.
    void set_samples(const SampleSet& samples);
    void set_samples(SampleSet&& samples);
    // Why training cannot proceed on the current samples, or "" when it can.
    std::string cannot_train_reason() const;
    bool ready() const { return cannot_train_reason().empty(); }

    // Continues from exported weights (a saved session) instead of the seeded initial ones.
    void start_from(const WeightSet& weights);

    // One mini-batch step; returns its (class-weighted) loss. Throws std::logic_error carrying
    // cannot_train_reason() when not ready.
    double step();

    SampleScore score() const { return score(samples_x_, labels_); }
    SampleScore score(const SampleSet& samples) const;

    WeightSet export_weights(std::uint32_t material_id = 0, std::uint64_t version = 0) const {
        WeightSet w = evaluated().export_folded(normalisation_, material_id, version);
        w.box = box_;
        return w;
    }
    // The network that scores and exports use: the averaged weights when averaging is on.
    Network evaluated() const;
    // The raw iterate the optimiser moves.
    const Network& network() const { return network_; }
    Network& network() { return network_; }
    const Normalisation& normalisation() const { return normalisation_; }
    const TrainingOptions& options() const { return options_; }
    float learning_rate() const { return optimiser_.learning_rate(); }
    std::int64_t steps() const { return steps_; }
    int divergences() const { return divergences_; }
    std::size_t sample_count() const { return labels_.size(); }

  private:
    SampleScore score(const std::vector<float>& x, const std::vector<std::uint8_t>& labels) const;
    void next_batch();
    void jitter_position(std::size_t sample, std::span<float> row);
    bool jitters() const { return !positions_.empty(); }
    bool has_positions() const {
        return position_index_[0] >= 0 && position_index_[1] >= 0 && position_index_[2] >= 0;
    }
    void update_position_box(const SampleSet& samples);
    bool diverged(double batch_loss) const;
    void recover_from_divergence();
    void maybe_checkpoint(double batch_loss);
    void update_average();
    void restart_average();

    int inputs_;
    std::vector<float> noise_;  // per input: input_noise or position_noise
    bool noisy_ = false;        // any of noise_ > 0
    Normalisation normalisation_;
    TrainingOptions options_;
    Network network_;
    Optimiser optimiser_;
    SplitMix64 rng_;

    // position_jitter: the axis-only inputs by index, each axis's plain position input, and
    // per sample its raw x, y, z (empty when jitter is off).
    std::vector<std::pair<int, FeatureInput>> axis_inputs_;
    std::array<int, 3> position_index_{-1, -1, -1};
    std::vector<float> positions_;
    PositionBox box_;

    std::vector<float> samples_x_;  // normalised, row-major
    std::vector<std::uint8_t> labels_;
    std::size_t material_count_ = 0;  // labels_ that are 1
    float class_weight_[2] = {1, 1};
    std::vector<std::uint32_t> order_;  // shuffled sample order, consumed a batch at a time
    std::size_t cursor_ = 0;

    std::vector<float> grad_, noisy_row_;
    std::vector<float> good_params_;
    std::vector<float> average_;
    std::int64_t averaged_steps_ = 0;
    double good_loss_ = 0;
    double window_loss_ = 0;
    int window_steps_ = 0;
    std::int64_t steps_ = 0;
    int divergences_ = 0;
};

}  // namespace volpaint
