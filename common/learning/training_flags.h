#pragma once
// The command-line flags of a TrainingOptions, the same on every program that trains a network
// (the trainer and the benchmarks): --hidden, --optimiser, --learning-rate, --seed, the input
// noise and position jitter, the position box and the background prior.
#include "common/base/cli.h"
#include "common/learning/network_trainer.h"

namespace volpaint {

// Binds the flags to `t` and `learning_rate`, which must outlive the parse. --learning-rate goes
// to `learning_rate`, where 0 means the optimiser's default: apply_learning_rate() after the
// parse, when the optimiser is known whatever the flags' order.
void declare_training_flags(cli::Program& cli, TrainingOptions& t, double& learning_rate);

// `learning_rate` when above 0, else the default of t's optimiser (SGD wants about 0.1).
void apply_learning_rate(double learning_rate, TrainingOptions& t);

}  // namespace volpaint
