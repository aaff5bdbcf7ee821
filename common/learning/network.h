#pragma once
// The m-n-1 sigmoid network as training sees it: weights act on normalised inputs. Parameters
// live in one flat vector (w1 hidden x inputs row-major, b1, w2, b2) so optimisers, checkpoints
// and finite-difference tests treat them uniformly.
#include <cstdint>
#include <span>
#include <vector>

#include "common/features/normalisation.h"
#include "common/learning/weight_set.h"

namespace volpaint {

// log(1 + e^x) without overflow for any finite x.
inline double softplus(double x) {
    return x > 0 ? x + std::log1p(std::exp(-x)) : std::log1p(std::exp(x));
}

class Network {
  public:
    // Weights uniform in +-1/sqrt(fan-in), biases zero; the same seed gives the same net.
    Network(int inputs, int hidden, std::uint64_t seed);

    int inputs() const { return inputs_; }
    int hidden() const { return hidden_; }
    std::span<float> parameters() { return params_; }
    std::span<const float> parameters() const { return params_; }
    std::size_t parameter_count() const { return params_.size(); }

    // The output pre-activation and the probability of "material" for normalised inputs x.
    float logit(std::span<const float> x) const;
    float probability(std::span<const float> x) const { return stable_sigmoid(logit(x)); }

    // Adds weight * d(cross-entropy)/d(parameters) for one sample (target 0 or 1) into grad and
    // returns weight * cross-entropy. Computed from the logit, so it is finite for any weights.
    double accumulate_gradient(std::span<const float> x, float target, float weight,
                               std::span<float> grad) const;

    // Raw-unit weights: normalisation folded into layer 1 (in double, then rounded once).
    WeightSet export_folded(const Normalisation& norm, std::uint32_t material_id = 0,
                            std::uint64_t version = 0) const;
    // The inverse: takes exported weights back to normalised units, so training resumes from a
    // saved session. Throws std::invalid_argument when the shapes differ.
    void import_folded(const WeightSet& weights, const Normalisation& norm);

  private:
    std::size_t w1_at(int h, int i) const { return std::size_t(h) * inputs_ + i; }
    std::size_t b1_at(int h) const { return std::size_t(hidden_) * inputs_ + h; }
    std::size_t w2_at(int h) const { return std::size_t(hidden_) * (inputs_ + 1) + h; }
    std::size_t b2_at() const { return std::size_t(hidden_) * (inputs_ + 2); }

    int inputs_;
    int hidden_;
    std::vector<float> params_;
};

// Binary cross-entropy of a logit against a 0/1 target: softplus(z) - target * z.
inline double cross_entropy_from_logit(double z, double target) {
    return softplus(z) - target * z;
}

}  // namespace volpaint
