#include "common/learning/network_trainer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/base/json_field.h"
#include "common/features/features.h"
#include "common/learning/weight_set.h"

namespace volpaint {

namespace {
// A checkpoint is taken after this many steps without divergence.
constexpr int kCheckpointSteps = 16;
// A batch loss this far above the last good loss (in nats) is an explosion, not noise: a
// balanced batch of an untrained net scores ln 2 = 0.69.
constexpr double kExplosionMargin = 2.0;
constexpr float kStepReduction = 0.3f;
constexpr float kSmallestLearningRate = 1e-7f;

bool all_finite(std::span<const float> v) {
    return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
}

std::vector<bool> position_inputs(const FeatureSpec& spec) {
    std::vector<bool> out;
    for (const FeatureInput& in : spec.inputs()) out.push_back(in.axis_only());
    return out;
}

std::vector<float> noise_per_input(const std::vector<bool>& is_position, const TrainingOptions& o) {
    std::vector<float> out;
    for (bool p : is_position) out.push_back(p ? o.position_noise : o.input_noise);
    return out;
}
}  // namespace

NetworkTrainer::NetworkTrainer(const FeatureSpec& spec, Normalisation normalisation,
                               TrainingOptions options)
    : NetworkTrainer(position_inputs(spec), std::move(normalisation), options) {
    const std::vector<FeatureInput> inputs = spec.inputs();
    for (int i = 0; i < int(inputs.size()); ++i) {
        if (!inputs[i].axis_only()) continue;
        axis_inputs_.emplace_back(i, inputs[i]);
        if (inputs[i].kind == InputKind::Position) position_index_[inputs[i].axis] = i;
    }
}

NetworkTrainer::NetworkTrainer(int inputs, Normalisation normalisation, TrainingOptions options)
    : NetworkTrainer(std::vector<bool>(std::max(inputs, 0), false), std::move(normalisation),
                     options) {}

NetworkTrainer::NetworkTrainer(std::vector<bool> is_position, Normalisation normalisation,
                               TrainingOptions options)
    : inputs_(static_cast<int>(is_position.size())),
      noise_(noise_per_input(is_position, options)),
      noisy_(std::any_of(noise_.begin(), noise_.end(), [](float n) { return n > 0; })),
      normalisation_(std::move(normalisation)),
      options_(options),
      network_(inputs_, options.hidden, options.seed),
      optimiser_(options.optimiser, network_.parameter_count(), options.learning_rate,
                 options.momentum),
      rng_(options.seed ^ 0x5eedULL),
      grad_(network_.parameter_count()),
      noisy_row_(is_position.size()),
      good_params_(network_.parameters().begin(), network_.parameters().end()),
      good_loss_(std::log(2.0)) {
    if (normalisation_.size() != inputs_)
        throw std::invalid_argument("trainer: normalisation has " +
                                    std::to_string(normalisation_.size()) + " features, expected " +
                                    std::to_string(inputs_));
    if (options.batch_size <= 0) throw std::invalid_argument("trainer: batch size must be > 0");
}

void NetworkTrainer::set_samples(const SampleSet& samples) {
    set_samples(SampleSet(samples));
}

void NetworkTrainer::set_samples(SampleSet&& samples) {
    if (samples.inputs != inputs_ && samples.size() > 0)
        throw std::invalid_argument("trainer: samples have " + std::to_string(samples.inputs) +
                                    " features, the network " + std::to_string(inputs_));
    const std::size_t n = samples.size();
    const std::size_t n1 = samples.material_count(), n0 = n - n1;
    positions_.clear();
    update_position_box(samples);
    const bool jitter = options_.position_jitter > 0 && has_positions();
    for (std::size_t i = 0; jitter && i < n; ++i)
        for (const int at : position_index_) positions_.push_back(samples.row(i)[at]);
    // Normalised where they lie: the samples' rows become the trainer's, no second copy.
    for (std::size_t i = 0; i < n; ++i) {
        const std::span<float> row(samples.features.data() + i * inputs_, inputs_);
        normalisation_.apply(row, row);
    }
    samples_x_ = std::move(samples.features);
    samples_x_.resize(n * inputs_);  // an empty set of another width
    labels_ = std::move(samples.labels);
    material_count_ = n1;
    class_weight_[0] = class_weight_[1] = 1.0f;
    if (options_.class_balance && n0 > 0 && n1 > 0) {
        class_weight_[0] = static_cast<float>(double(n) / (2.0 * n0));
        class_weight_[1] = static_cast<float>(double(n) / (2.0 * n1));
    }
    order_.resize(n);
    for (std::size_t i = 0; i < n; ++i) order_[i] = static_cast<std::uint32_t>(i);
    cursor_ = n;  // reshuffle before the next batch
    // New paint may legitimately raise the loss: judge explosions against the new baseline.
    const auto p = network_.parameters();
    std::copy(p.begin(), p.end(), good_params_.begin());
    good_loss_ = ready() ? score().loss : std::log(2.0);
    window_loss_ = 0;
    window_steps_ = 0;
}

void NetworkTrainer::update_position_box(const SampleSet& samples) {
    box_ = {};
    if (options_.position_box_margin < 0 || !has_positions() || samples.size() == 0) return;
    for (int a = 0; a < 3; ++a) {
        float lo = 1, hi = 0;
        for (std::size_t i = 0; i < samples.size(); ++i) {
            const float p = samples.row(i)[position_index_[a]];
            lo = std::min(lo, p), hi = std::max(hi, p);
        }
        box_.lo[a] = std::clamp(lo - options_.position_box_margin, 0.0f, 1.0f);
        box_.hi[a] = std::clamp(hi + options_.position_box_margin, box_.lo[a], 1.0f);
    }
}

std::string NetworkTrainer::cannot_train_reason() const {
    if (labels_.empty()) return "no painted samples: paint some material and some background";
    // Counted when the samples came: this is asked at every step.
    const std::size_t n1 = material_count_;
    if (n1 == 0) return "no material samples: paint some material as well as background";
    if (n1 == labels_.size())
        return "no background samples: paint some background as well as material";
    if (optimiser_.learning_rate() < kSmallestLearningRate)
        return "training diverged repeatedly; the step shrank below " +
               std::to_string(kSmallestLearningRate);
    return "";
}

void NetworkTrainer::next_batch() {
    if (cursor_ < order_.size() && cursor_ + options_.batch_size <= order_.size()) return;
    for (std::size_t i = order_.size(); i > 1; --i) std::swap(order_[i - 1], order_[rng_.below(i)]);
    cursor_ = 0;
}

double NetworkTrainer::step() {
    if (const std::string reason = cannot_train_reason(); !reason.empty())
        throw std::logic_error("trainer: " + reason);
    next_batch();
    const std::size_t end = std::min(order_.size(), cursor_ + options_.batch_size);
    std::fill(grad_.begin(), grad_.end(), 0.0f);
    double loss = 0;
    const float inv_batch = 1.0f / static_cast<float>(end - cursor_);
    for (std::size_t k = cursor_; k < end; ++k) {
        const std::uint32_t i = order_[k];
        std::span<const float> x(samples_x_.data() + std::size_t(i) * inputs_, inputs_);
        if (noisy_ || jitters()) {
            std::copy(x.begin(), x.end(), noisy_row_.begin());
            if (jitters()) jitter_position(i, noisy_row_);
            for (int f = 0; f < inputs_; ++f)
                if (noise_[f] > 0) noisy_row_[f] += noise_[f] * rng_.normal();
            x = noisy_row_;
        }
        const int y = labels_[i];
        loss += network_.accumulate_gradient(x, float(y), class_weight_[y] * inv_batch, grad_);
    }
    cursor_ = end;
    if (options_.weight_decay > 0) {
        auto p = network_.parameters();
        const int h = network_.hidden(), m = network_.inputs();
        for (int j = 0; j < h * m; ++j) grad_[j] += options_.weight_decay * p[j];
        for (int j = 0; j < h; ++j)
            grad_[h * (m + 1) + j] += options_.weight_decay * p[h * (m + 1) + j];
    }
    ++steps_;
    if (!std::isfinite(loss) || !all_finite(grad_) || diverged(loss)) {
        recover_from_divergence();
        return loss;
    }
    optimiser_.step(network_.parameters(), grad_);
    if (!all_finite(network_.parameters())) {
        recover_from_divergence();
        return loss;
    }
    update_average();
    maybe_checkpoint(loss);
    return loss;
}

void NetworkTrainer::jitter_position(std::size_t sample, std::span<float> row) {
    float p[3];
    for (int a = 0; a < 3; ++a)
        p[a] = box_.clamp(a, positions_[sample * 3 + a] + options_.position_jitter * rng_.normal());
    for (const auto& [at, in] : axis_inputs_)
        row[at] =
            (axis_input(in, p[in.axis]) - normalisation_.offset[at]) * normalisation_.scale[at];
}

void NetworkTrainer::start_from(const WeightSet& weights) {
    network_.import_folded(weights, normalisation_);
    const auto p = network_.parameters();
    std::copy(p.begin(), p.end(), good_params_.begin());
    restart_average();
}

void NetworkTrainer::restart_average() {
    const auto p = network_.parameters();
    average_.assign(p.begin(), p.end());
    averaged_steps_ = 0;
}

void NetworkTrainer::update_average() {
    if (options_.average_steps <= 0) return;
    if (average_.size() != network_.parameter_count()) restart_average();
    // Warm-up: a plain mean of the steps so far until there are average_steps of them.
    ++averaged_steps_;
    const double keep = std::min(1.0 - 1.0 / options_.average_steps,
                                 1.0 - 1.0 / static_cast<double>(averaged_steps_ + 1));
    const auto p = network_.parameters();
    for (std::size_t i = 0; i < average_.size(); ++i)
        average_[i] = static_cast<float>(keep * average_[i] + (1.0 - keep) * p[i]);
}

Network NetworkTrainer::evaluated() const {
    Network n = network_;
    if (options_.average_steps > 0 && average_.size() == n.parameter_count())
        std::copy(average_.begin(), average_.end(), n.parameters().begin());
    return n;
}

bool NetworkTrainer::diverged(double batch_loss) const {
    return batch_loss > good_loss_ + kExplosionMargin;
}

void NetworkTrainer::recover_from_divergence() {
    ++divergences_;
    std::copy(good_params_.begin(), good_params_.end(), network_.parameters().begin());
    optimiser_.reset();
    optimiser_.set_learning_rate(optimiser_.learning_rate() * kStepReduction);
    restart_average();
    window_loss_ = 0;
    window_steps_ = 0;
}

void NetworkTrainer::maybe_checkpoint(double batch_loss) {
    window_loss_ += batch_loss;
    if (++window_steps_ < kCheckpointSteps) return;
    const double mean = window_loss_ / window_steps_;
    window_loss_ = 0;
    window_steps_ = 0;
    if (!std::isfinite(mean) || mean > good_loss_ + 0.5 * kExplosionMargin) return;
    const auto p = network_.parameters();
    std::copy(p.begin(), p.end(), good_params_.begin());
    good_loss_ = mean;
}

SampleScore NetworkTrainer::score(const SampleSet& samples) const {
    std::vector<float> x(samples.size() * inputs_);
    for (std::size_t i = 0; i < samples.size(); ++i)
        normalisation_.apply(samples.row(i), std::span<float>(x.data() + i * inputs_, inputs_));
    return score(x, samples.labels);
}

SampleScore NetworkTrainer::score(const std::vector<float>& x,
                                  const std::vector<std::uint8_t>& labels) const {
    const Network net = evaluated();
    double loss[2] = {0, 0}, wrong[2] = {0, 0};
    std::size_t count[2] = {0, 0};
    for (std::size_t i = 0; i < labels.size(); ++i) {
        const int y = labels[i];
        const float z = net.logit(std::span<const float>(x.data() + i * inputs_, inputs_));
        loss[y] += cross_entropy_from_logit(z, y);
        wrong[y] += (z >= 0) != (y == 1);
        ++count[y];
    }
    SampleScore s;
    const std::size_t n = count[0] + count[1];
    if (n == 0) return s;
    s.error = (wrong[0] + wrong[1]) / double(n);
    int classes = 0;
    for (int c = 0; c < 2; ++c)
        if (count[c] > 0) {
            s.loss += loss[c] / count[c];
            s.balanced_error += wrong[c] / count[c];
            ++classes;
        }
    s.loss /= classes;
    s.balanced_error /= classes;
    return s;
}

void to_json(nlohmann::json& j, const TrainingOptions& o) {
    j = nlohmann::json{{"hidden", o.hidden},
                       {"optimiser", to_string(o.optimiser)},
                       {"learning_rate", o.learning_rate},
                       {"momentum", o.momentum},
                       {"batch_size", o.batch_size},
                       {"class_balance", o.class_balance},
                       {"weight_decay", o.weight_decay},
                       {"input_noise", o.input_noise},
                       {"position_noise", o.position_noise},
                       {"position_jitter", o.position_jitter},
                       {"position_box_margin", o.position_box_margin},
                       {"background_prior_margin", o.background_prior_margin},
                       {"background_prior_share", o.background_prior_share},
                       {"average_steps", o.average_steps},
                       {"seed", o.seed}};
}

void from_json(const nlohmann::json& j, TrainingOptions& options) {
    TrainingOptions o;
    o.hidden = json_field<int>(j, "hidden");
    o.optimiser = json_section("field 'optimiser'", [&] {
        return optimiser_from_string(json_field<std::string>(j, "optimiser"));
    });
    o.learning_rate = json_field<float>(j, "learning_rate");
    o.momentum = json_field<float>(j, "momentum");
    o.batch_size = json_field<int>(j, "batch_size");
    o.class_balance = json_field<bool>(j, "class_balance");
    o.weight_decay = json_field<float>(j, "weight_decay");
    o.input_noise = json_field<float>(j, "input_noise");
    // Sessions written before the noise was split had one level for every input.
    o.position_noise = json_field_or<float>(j, "position_noise", o.input_noise);
    // Sessions written before position_jitter existed trained without it.
    o.position_jitter = json_field_or<float>(j, "position_jitter", 0.0f);
    // Sessions written before the position box existed clamped nothing.
    o.position_box_margin = json_field_or<float>(j, "position_box_margin", -1.0f);
    // Sessions saved before the prior existed trained without it.
    o.background_prior_margin = json_field_or<float>(j, "background_prior_margin", -1.0f);
    o.background_prior_share = json_field_or<float>(j, "background_prior_share", 0.0f);
    // Sessions written before average_steps was saved lack it; they trained with the default.
    o.average_steps = json_field_or<int>(j, "average_steps", TrainingOptions{}.average_steps);
    o.seed = json_field<std::uint64_t>(j, "seed");
    if (o.hidden < 1 || o.hidden > kMaxWeightSetHidden)
        throw std::invalid_argument("field 'hidden': " + std::to_string(o.hidden) +
                                    " hidden units");
    if (o.batch_size < 1)
        throw std::invalid_argument("field 'batch_size': must be > 0, got " +
                                    std::to_string(o.batch_size));
    options = o;
}

}  // namespace volpaint
