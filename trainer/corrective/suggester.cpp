#include "trainer/corrective/suggester.h"

#include "trainer/engine/engine.h"

namespace volpaint {

namespace {
// Another seed than the live network's, so the two start (and settle) differently.
constexpr std::uint64_t second_seed_offset = 7919;
}  // namespace

Suggester::Suggester(const Engine& engine, SuggestionOptions options)
    : second_(engine, engine.options().seed + second_seed_offset), options_(options) {}

std::vector<Suggestion> Suggester::suggest(const Engine& engine, std::span<const float> p) {
    std::vector<float> q;
    if (second_.update(engine)) q = second_.classify(engine);
    const std::vector<float> scores = suggestion_scores(p, q, engine.live().paint, options_);
    return rank_suggestions(scores, p, engine.dims(), options_);
}

std::vector<Suggestion> Suggester::suggest(const Engine& engine) {
    const std::vector<float> p = engine.classify_volume(engine.materials().size() - 1);
    return suggest(engine, p);
}

}  // namespace volpaint
