#include "common/features/normalisation.h"

#include <cmath>

#include <gtest/gtest.h>

#include "synthetic_samples.h"

namespace volpaint {

namespace {
// Normalised features of the whole volume have mean ~0 and spread ~1, whatever the units.
void expect_unit_scaled(const Volume& v, const FeatureSpec& spec) {
    const Normalisation n = normalisation_from_volume(v, spec);
    ASSERT_EQ(n.size(), spec.input_count());
    std::vector<float> raw(n.size()), x(n.size());
    std::vector<double> sum(n.size()), sq(n.size());
    const Dims& d = v.dims();
    std::int64_t count = 0;
    for (int z = 0; z < d.z; ++z)
        for (int y = 0; y < d.y; ++y)
            for (int xx = 0; xx < d.x; ++xx, ++count) {
                extract_features(v, spec, xx, y, z, raw);
                n.apply(raw, x);
                for (int i = 0; i < n.size(); ++i) {
                    ASSERT_TRUE(std::isfinite(x[i]));
                    sum[i] += x[i];
                    sq[i] += double(x[i]) * x[i];
                }
            }
    for (int i = 0; i < n.size(); ++i) {
        EXPECT_NEAR(sum[i] / count, 0.0, 0.2) << spec.input_names()[i];
        EXPECT_NEAR(std::sqrt(sq[i] / count), 1.0, 0.25) << spec.input_names()[i];
    }
}
}  // namespace

class AnyRange : public ::testing::TestWithParam<double> {};

TEST_P(AnyRange, FeaturesComeOutOfOrderOne) {
    const double unit = GetParam();
    SplitMix64 rng(1);
    const auto v = testing::make_volume(12, [&](int x, int, int) {
        return static_cast<float>(unit * (x < 6 ? 1.0 : 3.0) + unit * 0.3 * rng.unit());
    });
    expect_unit_scaled(v, FeatureSpec::paper_scalar());
}

// uint8, int16 CT, 1e-6 and 1e6 floats, and +-1e30.
INSTANTIATE_TEST_SUITE_P(Normalisation, AnyRange, ::testing::Values(40.0, 1000.0, 1e-6, 1e6, 1e30));

TEST(Normalisation, ConstantVolumeStaysFinite) {
    const auto v = testing::make_volume(8, [](int, int, int) { return 7.0f; });
    const auto n = normalisation_from_volume(v, FeatureSpec::paper_scalar());
    for (int i = 0; i < n.size(); ++i) {
        EXPECT_TRUE(std::isfinite(n.scale[i]) && n.scale[i] > 0);
        EXPECT_TRUE(std::isfinite(n.offset[i]));
    }
    EXPECT_FLOAT_EQ(n.offset[0], 7.0f);
    EXPECT_FLOAT_EQ(n.scale[0], 1.0f / 7.0f);
}

TEST(Normalisation, NanVoxelsAreIgnoredAndMapToTheMean) {
    auto v = testing::make_volume(8, [](int x, int, int) { return float(x); });
    v.at(3, 3, 3) = std::nanf("");
    const FeatureSpec spec{
        .channels = 1, .value = true, .gradient = false, .neighbours = 0, .position = false};
    const auto n = normalisation_from_volume(v, spec);
    EXPECT_TRUE(std::isfinite(n.offset[0]));
    std::vector<float> out(1);
    n.apply(std::vector<float>{std::nanf("")}, out);
    EXPECT_EQ(out[0], 0.0f);
}

TEST(Normalisation, FromSamples) {
    std::vector<float> f = {1, 100, 3, 300};  // two rows of two features
    const auto n = normalisation_from_samples(f, 2);
    EXPECT_FLOAT_EQ(n.offset[0], 2.0f);
    EXPECT_FLOAT_EQ(n.offset[1], 200.0f);
    EXPECT_FLOAT_EQ(n.scale[1], 0.01f);
}

}  // namespace volpaint
