#pragma once
// Gradient steps for the network's flat parameter vector: plain SGD with momentum (the paper's)
// and Adam.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace volpaint {

enum class OptimiserKind { SgdMomentum, Adam };
std::string to_string(OptimiserKind kind);
OptimiserKind optimiser_from_string(const std::string& name);  // "sgd" or "adam"; throws

class Optimiser {
  public:
    Optimiser(OptimiserKind kind, std::size_t parameters, float learning_rate,
              float momentum = 0.9f);
    void step(std::span<float> params, std::span<const float> grad);
    // Forgets momentum and moment estimates (after restoring a checkpoint).
    void reset();
    float learning_rate() const { return learning_rate_; }
    void set_learning_rate(float lr) { learning_rate_ = lr; }
    OptimiserKind kind() const { return kind_; }

  private:
    OptimiserKind kind_;
    float learning_rate_;
    float momentum_;
    std::vector<float> m_, v_;
    double beta1_power_ = 1, beta2_power_ = 1;
};

}  // namespace volpaint
