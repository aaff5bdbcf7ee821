#include "trainer/corrective/second_opinion.h"

#include <stdexcept>

#include "common/classify/classify.h"
#include "common/features/normalisation.h"
#include "trainer/engine/engine.h"

namespace volpaint {

namespace {
TrainingOptions reseeded(TrainingOptions options, std::uint64_t seed) {
    options.seed = seed;
    return options;
}
}  // namespace

SecondOpinion::SecondOpinion(const Engine& engine, std::uint64_t seed, int steps_per_update)
    : trainer_(engine.spec(), normalisation_from_volume(engine.volume(), engine.spec()),
               reseeded(engine.options(), seed)),
      steps_per_update_(steps_per_update) {}

bool SecondOpinion::update(const Engine& engine) {
    trainer_.set_samples(engine.live_samples());
    if (!trainer_.ready()) return false;
    for (int i = 0; i < steps_per_update_; ++i) trainer_.step();
    return true;
}

std::vector<float> SecondOpinion::classify(const Engine& engine) const {
    if (!trained()) throw std::logic_error("second opinion: not trained yet");
    std::vector<float> p(static_cast<std::size_t>(engine.dims().count()));
    classify_volume(engine.volume(), engine.spec(), trainer_.export_weights(), p);
    return p;
}

}  // namespace volpaint
