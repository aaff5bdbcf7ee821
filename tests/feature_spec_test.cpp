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
    const auto scalar = FeatureSpec::paper_squared_scalar().inputs();
    EXPECT_EQ(scalar[1].kind, InputKind::GradientMagnitude);
    EXPECT_EQ(scalar.back(), (FeatureInput{.kind = InputKind::PositionSquared, .axis = 2}));
}

TEST(FeatureSpec, ExtractionIsEachInputsExpression) {
    Volume v({4, 3, 5}, 1, {0.5f, 1.0f, 2.0f});
    for (std::size_t i = 0; i < v.floats().size(); ++i) v.floats()[i] = float((i * 37) % 11) - 3.0f;
    FeatureSpec spec = FeatureSpec::paper_squared_scalar();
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

TEST(FeatureSpec, PositionEncodingsFollowPositionSquaredAndAreOptionalInJson) {
    FeatureSpec spec = FeatureSpec::paper_squared_scalar();
    spec.position_frequencies = 2;
    const auto inputs = spec.inputs();
    ASSERT_EQ(inputs.size(), 14u + 12u);
    EXPECT_EQ(inputs[14], (FeatureInput{.kind = InputKind::PositionSine, .axis = 0, .octave = 0}));
    EXPECT_EQ(inputs[17].name(1), "pos_x_cos1");
    EXPECT_EQ(inputs.back().name(1), "pos_z_cos1");
    nlohmann::json j = spec;
    EXPECT_EQ(j.get<FeatureSpec>(), spec);
    j.erase("position_frequencies");  // a message or session from before the encodings
    EXPECT_EQ(j.get<FeatureSpec>().position_frequencies, 0);
    spec.position_frequencies = FeatureSpec::kMaxPositionFrequencies + 1;
    EXPECT_THROW(spec.validate(), std::invalid_argument);
}

TEST(FeatureSpec, PositionEncodingValues) {
    Volume v({5, 3, 9}, 1, {1.0f, 1.0f, 1.0f});
    const FeatureInput sin_x1{.kind = InputKind::PositionSine, .axis = 0, .octave = 1};
    const FeatureInput cos_z0{.kind = InputKind::PositionCosine, .axis = 2, .octave = 0};
    EXPECT_NEAR(input_value(v, sin_x1, 1, 0, 0), 1.0f, 1e-6f);   // sin(2 pi / 4)
    EXPECT_NEAR(input_value(v, sin_x1, 2, 0, 0), 0.0f, 1e-6f);   // sin(pi)
    EXPECT_NEAR(input_value(v, cos_z0, 0, 0, 0), 1.0f, 1e-6f);   // cos(0)
    EXPECT_NEAR(input_value(v, cos_z0, 0, 0, 8), -1.0f, 1e-6f);  // cos(pi)
    // Bounds per brick stay tight where a brick spans less than a period.
    const Interval r = axis_input_range(cos_z0, 0.1f, 0.2f);
    EXPECT_NEAR(r.hi, std::cos(0.1f * 3.14159265f), 1e-4f);
    EXPECT_NEAR(r.lo, std::cos(0.2f * 3.14159265f), 1e-4f);
}

// Occupancy bounds rely on this: every value an axis-only input takes over an interval of
// positions lies in the range claimed for it.
TEST(FeatureSpec, AxisInputRangeHoldsEveryValue) {
    FeatureSpec spec = FeatureSpec::paper_squared_scalar();
    spec.position_frequencies = FeatureSpec::kMaxPositionFrequencies;
    for (const FeatureInput& in : spec.inputs())
        for (float lo = -0.1f; lo < 1.1f; lo += 0.07f)
            for (float hi = lo; hi < 1.2f; hi += 0.11f) {
                if (!in.axis_only()) continue;
                const Interval r = axis_input_range(in, lo, hi);
                for (int k = 0; k <= 200; ++k) {
                    const float v = axis_input(in, lo + (hi - lo) * float(k) / 200.0f);
                    EXPECT_LE(r.lo, v + 1e-6f);
                    EXPECT_GE(r.hi, v - 1e-6f);
                }
            }
}

}  // namespace volpaint

namespace volpaint {

TEST(FeatureSpecText, FormattedSpecsParseBack) {
    for (const char* name : {"paper", "recommended", "rgb6", "rgb12", "tf2d", "value,position2",
                             "recommended,posenc4", "value,posenc8"}) {
        const FeatureSpec spec = parse_feature_spec(name);
        EXPECT_EQ(parse_feature_spec(format_feature_spec(spec)), spec) << name;
    }
    EXPECT_TRUE(parse_feature_spec("recommended").position_squared);
    EXPECT_EQ(parse_feature_spec("recommended").position_frequencies, 3);  // the corpus's best
    EXPECT_EQ(parse_feature_spec("paper,position2"), FeatureSpec::paper_squared_scalar());
    EXPECT_THROW(parse_feature_spec("value,colour"), std::invalid_argument);
    EXPECT_EQ(parse_feature_spec("paper,posenc3").position_frequencies, 3);
    EXPECT_THROW(parse_feature_spec("value,posenc9"), std::invalid_argument);
    EXPECT_THROW(parse_feature_spec("value,posenc0"), std::invalid_argument);
}

}  // namespace volpaint
