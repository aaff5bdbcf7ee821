#pragma once
// The trainer's "where to paint next" for the live material: a second opinion kept warm on the
// same paint, and the suggestions ranked from both networks and the paint (suggestions.h).
#include <span>
#include <vector>

#include "trainer/corrective/second_opinion.h"
#include "trainer/corrective/suggestions.h"

namespace volpaint {

class Engine;

class Suggester {
  public:
    explicit Suggester(const Engine& engine, SuggestionOptions options = {});

    // Ranks spots from `p`, the live material's probability over the volume (classify_volume),
    // after training the second opinion on the current paint. Blocks for its training steps and
    // a classification of the volume (a fraction of a second on Colin27).
    std::vector<Suggestion> suggest(const Engine& engine, std::span<const float> p);
    // The same, classifying the live material itself (it must have weights).
    std::vector<Suggestion> suggest(const Engine& engine);

  private:
    SecondOpinion second_;
    SuggestionOptions options_;
};

}  // namespace volpaint
