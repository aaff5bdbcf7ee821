#pragma once
// Weight sets on disk as JSON ("volpaint-weights/1"): a list of WeightSets and optionally the
// feature spec they were trained for. For reproducing a result and for renderer tests.
#include <optional>
#include <string>
#include <vector>

#include "common/features/feature_spec.h"
#include "common/learning/weight_set.h"
#include "common/paint/material.h"

namespace volpaint {

struct WeightFile {
    std::optional<FeatureSpec> spec;
    std::vector<WeightSet> weight_sets;
    // Optional look of each weight set's material (same order), so that a saved result renders
    // exactly as it did when it was served.
    std::vector<MaterialStyle> styles;
};

// Throws std::runtime_error naming the file when it cannot be written.
void save_weights_json(const std::string& path, const std::vector<WeightSet>& weight_sets,
                       const std::optional<FeatureSpec>& spec = std::nullopt,
                       const std::vector<MaterialStyle>& styles = {});
// Throws std::runtime_error naming the file and the reason: unreadable, not JSON, wrong format,
// a missing field, a weight set whose array sizes do not fit its shape, or one whose inputs do
// not match the spec.
WeightFile load_weights_json(const std::string& path);

}  // namespace volpaint
