// OpacityRamp: the mapping, its text and JSON forms, and the refusals that name the input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/paint/material.h"
#include "common/paint/opacity_ramp.h"

namespace volpaint {
namespace {

TEST(OpacityRamp, MapsProbabilityMonotonicallyBetweenItsEnds) {
    const OpacityRamp crisp;
    EXPECT_EQ(crisp(0.0f), 0.0f);
    EXPECT_EQ(crisp(0.39f), 0.0f);
    EXPECT_NEAR(crisp(0.5f), 0.5f, 1e-6);
    EXPECT_EQ(crisp(0.61f), 1.0f);
    const OpacityRamp paper = OpacityRamp::linear();
    EXPECT_TRUE(paper.is_linear());
    for (float p : {0.0f, 0.1f, 0.37f, 1.0f}) EXPECT_FLOAT_EQ(paper(p), p);
    float last = 0;
    for (int i = 0; i <= 100; ++i) {
        const float v = crisp(float(i) / 100.0f);
        EXPECT_GE(v, last);
        last = v;
    }
}

TEST(OpacityRamp, ParsesTheFlagFormsAndRefusesOthersByName) {
    EXPECT_EQ(parse_opacity_ramp("linear"), OpacityRamp::linear());
    const OpacityRamp r = parse_opacity_ramp("0.5,0.2");
    EXPECT_NEAR(r.lo, 0.4f, 1e-6);
    EXPECT_NEAR(r.hi, 0.6f, 1e-6);
    for (const char* bad : {"", "0.5", "0.5,", "a,b", "0.5,0.2x", "0.5,0", "0.9,0.4", "nan,0.1"}) {
        try {
            parse_opacity_ramp(bad);
            ADD_FAILURE() << "accepted '" << bad << "'";
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos)
                << e.what();
        }
    }
}

TEST(OpacityRamp, TravelsInAMaterialsJsonAndOldJsonGetsTheDefault) {
    MaterialStyle style{
        .name = "brain", .colour = {1, 0, 0}, .opacity = 0.5f, .ramp = {0.2f, 0.3f}};
    const nlohmann::json j = style;
    EXPECT_EQ(j.at("ramp"), nlohmann::json::array({0.2f, 0.3f}));
    EXPECT_EQ(j.get<MaterialStyle>(), style);
    nlohmann::json old = j;
    old.erase("ramp");
    EXPECT_EQ(old.get<MaterialStyle>().ramp, OpacityRamp{});
    nlohmann::json bad = j;
    bad["ramp"] = {0.7, 0.3};
    EXPECT_THROW(bad.get<MaterialStyle>(), std::invalid_argument);
    bad["ramp"] = "crisp";
    EXPECT_THROW(bad.get<MaterialStyle>(), std::invalid_argument);
}

}  // namespace
}  // namespace volpaint
