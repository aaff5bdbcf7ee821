#pragma once
// The training flags the benches share, bound to a TrainingOptions whose values are the defaults.
#include "common/base/cli.h"
#include "common/learning/network_trainer.h"

namespace volpaint {

inline void declare_bench_training_flags(cli::Program& cl, TrainingOptions& t) {
    cli::value(cl, "hidden", t.hidden, "N", "hidden units")->check(cli::positive());
    cli::value(cl, "learning-rate", t.learning_rate, "LR", "step size");
    cli::value(cl, "weight-decay", t.weight_decay, "L2", "L2 on weights");
    cli::value(cl, "input-noise", t.input_noise, "SIGMA",
               "Gaussian noise on intensity inputs (normalised units)");
    cli::value(cl, "position-noise", t.position_noise, "SIGMA",
               "Gaussian noise on position inputs (normalised units)");
    cli::value(cl, "position-jitter", t.position_jitter, "P",
               "jitter of the sample's position, every position input recomputed from it");
    cli::value(cl, "position-box-margin", t.position_box_margin, "M",
               "position box margin (negative: off)");
    cli::value(cl, "background-prior-margin", t.background_prior_margin, "M",
               "background prior margin (negative: off)");
    cli::value(cl, "background-prior-share", t.background_prior_share, "S",
               "background prior: at most S times the painted samples");
    cli::value(cl, "seed", t.seed, "N", "network seed");
}

}  // namespace volpaint
