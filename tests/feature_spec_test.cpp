#include "common/feature_spec.h"
#include "common/features.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace volpaint {

TEST(FeatureSpec, InputCountsMatchThePaper) {
    EXPECT_EQ(FeatureSpec::paper_scalar().input_count(), 11);
    EXPECT_EQ(FeatureSpec::paper_rgb(6).input_count(), 24);
    EXPECT_EQ(FeatureSpec::paper_rgb(12).input_count(), 42);
    FeatureSpec value_only{
        .channels = 1, .value = true, .gradient = false, .neighbours = 0, .position = false};
    EXPECT_EQ(value_only.input_count(), 1);
}

TEST(FeatureSpec, NamesFollowTheFixedOrder) {
    const auto names = FeatureSpec::paper_scalar().input_names();
    ASSERT_EQ(names.size(), 11u);
    EXPECT_EQ(names[0], "value");
    EXPECT_EQ(names[1], "grad");
    EXPECT_EQ(names[2], "n+x1");
    EXPECT_EQ(names[7], "n-z1");
    EXPECT_EQ(names[10], "pos_z");
}

TEST(FeatureSpec, PositionSquaredIsAppendedAndOptionalInJson) {
    FeatureSpec spec = FeatureSpec::paper_scalar();
    spec.position_squared = true;
    EXPECT_EQ(spec.input_count(), 14);
    EXPECT_EQ(spec.input_names()[11], "pos_x2");
    nlohmann::json j = spec;
    EXPECT_EQ(j.get<FeatureSpec>(), spec);
    j.erase("position_squared");
    EXPECT_FALSE(j.get<FeatureSpec>().position_squared);
}

TEST(FeatureSpec, PositionSquaredValues) {
    FeatureSpec spec{.channels = 1,
                     .value = false,
                     .gradient = false,
                     .neighbours = 0,
                     .position = true,
                     .position_squared = true};
    Volume v({5, 3, 1}, 1);
    std::vector<float> f(6);
    extract_features(v, spec, 0, 1, 0, f);
    EXPECT_EQ(f, (std::vector<float>{0.0f, 0.5f, 0.0f, 1.0f, 0.0f, 1.0f}));  // n == 1: pos 0
    extract_features(v, spec, 3, 2, 0, f);
    EXPECT_FLOAT_EQ(f[3], 0.25f);  // (2 * 0.75 - 1)^2
    EXPECT_FLOAT_EQ(f[4], 1.0f);
}

TEST(FeatureSpec, JsonRoundTripAndValidation) {
    const auto spec = FeatureSpec::paper_rgb(12);
    nlohmann::json j = spec;
    EXPECT_EQ(j.get<FeatureSpec>(), spec);
    j["neighbours"] = 7;
    EXPECT_THROW(j.get<FeatureSpec>(), std::invalid_argument);
    j["neighbours"] = 6;
    j["gradient"] = true;
    EXPECT_THROW(j.get<FeatureSpec>(), std::invalid_argument);
}

}  // namespace volpaint
