#include "common/learning/training_flags.h"

#include "common/learning/optimiser.h"

namespace volpaint {

void declare_training_flags(cli::Program& cli, TrainingOptions& t, double& learning_rate) {
    cli::value(cli, "hidden", t.hidden, "N", "hidden units of each material's network")
        ->check(cli::positive());
    cli::word(
        cli, "optimiser", {"adam", "sgd"}, to_string(t.optimiser),
        [&t](const std::string& name) { t.optimiser = optimiser_from_string(name); },
        "adam or sgd (with momentum, the paper's)");
    cli::value(cli, "learning-rate", learning_rate, "R", "step size (0: the optimiser's default)")
        ->check(cli::at_least(0));
    cli::value(cli, "seed", t.seed, "N", "seed of the network's initial weights and sample order");
    cli::value(cli, "input-noise", t.input_noise, "SIGMA",
               "training noise on intensity inputs (normalised units)")
        ->check(cli::at_least(0));
    cli::value(cli, "position-noise", t.position_noise, "SIGMA",
               "training noise on position inputs (normalised units)")
        ->check(cli::at_least(0));
    cli::value(cli, "position-jitter", t.position_jitter, "P",
               "training jitter of each painted voxel's position (fraction of each axis; every "
               "position input follows it)")
        ->check(cli::at_least(0));
    cli::value(cli, "position-box-margin", t.position_box_margin, "M",
               "position inputs clamped into the painted box widened by M (fraction of each axis) "
               "so nothing extrapolates past the paint; negative: off");
    cli::value(cli, "background-prior-margin", t.background_prior_margin, "M",
               "voxels valued more than M (fraction of the display window) outside the "
               "material's painted values train as not material; negative: off");
    cli::value(cli, "background-prior-share", t.background_prior_share, "S",
               "the background prior adds at most S times the painted samples")
        ->check(cli::at_least(0));
}

void apply_learning_rate(double learning_rate, TrainingOptions& t) {
    if (learning_rate > 0)
        t.learning_rate = static_cast<float>(learning_rate);
    else if (t.optimiser == OptimiserKind::SgdMomentum)
        t.learning_rate = 0.1f;
}

}  // namespace volpaint
