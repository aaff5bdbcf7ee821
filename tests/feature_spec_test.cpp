#include "common/features/feature_spec.h"
#include "common/features/feature_spec_text.h"
#include "common/features/features.h"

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

TEST(FeatureSpec, InputListIsTheOneOrder) {
    const FeatureSpec rgb = FeatureSpec::paper_rgb(12);
    const std::vector<FeatureInput> inputs = rgb.inputs();
    ASSERT_EQ(inputs.size(), 42u);
    EXPECT_EQ(inputs[0], (FeatureInput{.kind = InputKind::Tap, .channel = 0}));
    EXPECT_EQ(inputs[8],
              (FeatureInput{.kind = InputKind::Tap, .channel = 2, .offset = {-1, 0, 0}}));
    EXPECT_EQ(inputs[38],
              (FeatureInput{.kind = InputKind::Tap, .channel = 2, .offset = {0, 0, -2}}));
    EXPECT_EQ(inputs[41], (FeatureInput{.kind = InputKind::Position, .axis = 2}));
    const auto names = rgb.input_names();
    EXPECT_EQ(names[5], "n+x1_b");
    EXPECT_EQ(names[8], "n-x1_b");
    EXPECT_EQ(names[38], "n-z2_b");
    EXPECT_EQ(names[39], "pos_x");
    const auto scalar = FeatureSpec::recommended_scalar().inputs();
    EXPECT_EQ(scalar[1].kind, InputKind::GradientMagnitude);
    EXPECT_EQ(scalar.back(), (FeatureInput{.kind = InputKind::PositionSquared, .axis = 2}));
}

TEST(FeatureSpec, ExtractionIsEachInputsExpression) {
    Volume v({4, 3, 5}, 1, {0.5f, 1.0f, 2.0f});
    for (std::size_t i = 0; i < v.data().size(); ++i) v.data()[i] = float((i * 37) % 11) - 3.0f;
    FeatureSpec spec = FeatureSpec::recommended_scalar();
    spec.neighbours = 12;
    const auto inputs = spec.inputs();
    std::vector<float> f(inputs.size());
    extract_features(v, spec, 3, 0, 2, f);
    for (std::size_t i = 0; i < inputs.size(); ++i)
        EXPECT_EQ(f[i], input_value(v, inputs[i], 3, 0, 2)) << inputs[i].name(1);
    EXPECT_EQ(f[0], v.at(3, 0, 2));
    EXPECT_EQ(f[2], v.at(3, 0, 2));               // +x clamps at the border
    EXPECT_EQ(f[5], v.at(3, 0, 2));               // -y clamps at the border
    EXPECT_FLOAT_EQ(f[inputs.size() - 4], 0.5f);  // pos_z = 2 / 4
}

// Occupancy bounds rely on this: every value an axis-only input takes over an interval of
// positions lies in the range claimed for it.
TEST(FeatureSpec, AxisInputRangeHoldsEveryValue) {
    for (const InputKind kind : {InputKind::Position, InputKind::PositionSquared})
        for (float lo = -0.1f; lo < 1.1f; lo += 0.07f)
            for (float hi = lo; hi < 1.2f; hi += 0.11f) {
                const Interval r = axis_input_range(kind, lo, hi);
                for (int k = 0; k <= 20; ++k) {
                    const float v = axis_input(kind, lo + (hi - lo) * float(k) / 20.0f);
                    EXPECT_LE(r.lo, v + 1e-6f);
                    EXPECT_GE(r.hi, v - 1e-6f);
                }
            }
}

}  // namespace volpaint

namespace volpaint {

TEST(FeatureSpecText, FormattedSpecsParseBack) {
    for (const char* name : {"paper", "recommended", "rgb6", "rgb12", "tf2d", "value,position2"}) {
        const FeatureSpec spec = parse_feature_spec(name);
        EXPECT_EQ(parse_feature_spec(format_feature_spec(spec)), spec) << name;
    }
    EXPECT_TRUE(parse_feature_spec("recommended").position_squared);
    EXPECT_THROW(parse_feature_spec("value,colour"), std::invalid_argument);
}

}  // namespace volpaint
