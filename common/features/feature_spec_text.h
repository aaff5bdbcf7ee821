#pragma once
// FeatureSpec from and to the short text of the command line: `--features paper`,
// `--features value,gradient,n12,position`, `--features rgb6`, `--features recommended,posenc4`.
#include <string>

#include "common/features/feature_spec.h"

namespace volpaint {

// Names: recommended (paper + position2: the measured best on Colin27), paper
// (value,gradient,n6,position), value, tf2d (value,gradient), rgb6, rgb12, or a comma list of
// value, gradient, n0/n6/n12, position, position2 (squared centred position), posencN (sin/cos
// position encodings at N octaves), rgb; paper or recommended may start the list, the rest adding
// to it. Throws std::invalid_argument naming the token.
FeatureSpec parse_feature_spec(const std::string& text);
std::string format_feature_spec(const FeatureSpec& spec);

}  // namespace volpaint
