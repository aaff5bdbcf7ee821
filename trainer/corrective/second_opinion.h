#pragma once
// A second network, seeded differently from the live material's, trained on the same paint:
// where the two disagree, the paint does not pin the answer down, so more paint there teaches
// the most. It trains in the caller's thread, warm (from where it was), a fixed number of steps.
#include <cstdint>
#include <vector>

#include "common/learning/network_trainer.h"

namespace volpaint {

class Engine;

class SecondOpinion {
  public:
    // Takes the engine's spec, normalisation recipe and options, with another seed.
    SecondOpinion(const Engine& engine, std::uint64_t seed, int steps_per_update = 2000);

    // Hands over the live material's samples and trains; returns false when they cannot train
    // yet (no paint of one class), leaving the previous weights.
    bool update(const Engine& engine);
    bool trained() const { return trainer_.steps() > 0; }
    // Its probability of the live material over the whole volume (it must have trained).
    std::vector<float> classify(const Engine& engine) const;

  private:
    NetworkTrainer trainer_;
    int steps_per_update_;
};

}  // namespace volpaint
