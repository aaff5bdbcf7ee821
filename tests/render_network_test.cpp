// The generated shader network against the CPU network, voxel by voxel, through a probability
// slice rendered with the same generated feature and network code as the ray caster.
#include <cmath>

#include <gtest/gtest.h>

#include "common/features/feature_spec_text.h"
#include "common/features/features.h"
#include "render_fixtures.h"
#include "renderer/osmesa_context.h"
#include "renderer/volume_renderer.h"

namespace volpaint {
namespace {

// Texels are unorm16 over the volume's range (a step of 255 / 65535 here) and llvmpipe's exp
// is accurate to about 1e-6 relative: 2e-3 in probability leaves room for both.
constexpr float kProbabilityTolerance = 2e-3f;

float max_slice_error(VolumeRenderer& r, const Volume& v, const FeatureSpec& spec,
                      const WeightSet& w, int z) {
    const auto gl = r.render_probability_slice(z);
    std::vector<float> f(std::size_t(spec.input_count()));
    const std::vector<FeatureInput> inputs = spec.inputs();
    float worst = 0;
    for (int y = 0; y < v.dims().y; ++y)
        for (int x = 0; x < v.dims().x; ++x) {
            extract_features(v, inputs, x, y, z, f, w.box);
            const float cpu = w.evaluate(f);
            const float got = gl[std::size_t(y) * v.dims().x + x];
            EXPECT_FALSE(std::isnan(got));
            worst = std::max(worst, std::abs(cpu - got));
        }
    return worst;
}

void expect_matches_cpu(const std::shared_ptr<const Volume>& volume, const FeatureSpec& spec,
                        int hidden, const PositionBox& box = {}) {
    OsMesaContext context(8, 8);
    VolumeRenderer r(context);
    r.set_scene(test::live_scene(volume, spec, hidden));
    WeightSet w = test::random_weights(spec, hidden, 11 + hidden);
    w.box = box;
    ASSERT_TRUE(r.update_weights(w));
    // Border slices exercise the clamped neighbours, the middle one the interior.
    for (int z : {0, 1, int(volume->dims().z) / 2, int(volume->dims().z) - 1})
        EXPECT_LT(max_slice_error(r, *volume, spec, w, z), kProbabilityTolerance) << "slice " << z;
}

TEST(RenderNetwork, ScalarPaperSpecMatchesCpuPerVoxel) {
    expect_matches_cpu(test::small_head(24), FeatureSpec::paper_scalar(), 5);
}

TEST(RenderNetwork, ScalarTwelveNeighboursMatchesCpuPerVoxel) {
    FeatureSpec spec = FeatureSpec::paper_scalar();
    spec.neighbours = 12;
    expect_matches_cpu(test::small_head(20), spec, 8);
}

TEST(RenderNetwork, RecommendedSpecWithSquaredPositionMatchesCpuPerVoxel) {
    expect_matches_cpu(test::small_head(20), FeatureSpec::paper_squared_scalar(), 16);
}

// The highest octave has the most to lose from a different sine or position rounding.
TEST(RenderNetwork, PositionEncodingsMatchCpuPerVoxel) {
    FeatureSpec spec = FeatureSpec::paper_squared_scalar();
    spec.position_frequencies = FeatureSpec::kMaxPositionFrequencies;
    expect_matches_cpu(test::small_head(20), spec, 8);
}

// The weights' position box, clamped in the shader as on the CPU: slices 0 and 1 lie below the
// box along z, the last one above it, and x and y are clamped on both sides.
TEST(RenderNetwork, APositionBoxMatchesCpuPerVoxel) {
    FeatureSpec spec = FeatureSpec::recommended_scalar();
    expect_matches_cpu(test::small_head(20), spec, 8, {{0.25f, 0.1f, 0.3f}, {0.6f, 0.8f, 0.7f}});
}

TEST(RenderNetwork, PositionEncodingsAloneMatchCpuPerVoxel) {
    const FeatureSpec spec = parse_feature_spec("value,posenc3");
    expect_matches_cpu(test::small_head(16), spec, 5);
}

TEST(RenderNetwork, ColourSpecMatchesCpuPerVoxel) {
    auto volume = std::make_shared<Volume>(make_rgb_phantom(16, 5).volume);
    expect_matches_cpu(volume, FeatureSpec::paper_rgb(12), 3);
}

TEST(RenderNetwork, AnisotropicSpacingMatchesCpuPerVoxel) {
    auto v = std::make_shared<Volume>(make_head_phantom(16, 2).volume);
    v->set_spacing({0.7f, 1.0f, 2.5f});
    expect_matches_cpu(v, FeatureSpec::paper_scalar(), 4);
}

// Pre-activations of +-1e4 (hidden and output): the clamped exponent gives 0 or 1 (to 1e-6,
// in fact 6e-39 and exactly 1), never NaN or Inf.
TEST(RenderNetwork, SigmoidExtremesGiveZeroOrOneNeverNaN) {
    const FeatureSpec spec{
        .channels = 1, .value = true, .gradient = false, .neighbours = 0, .position = false};
    auto v = std::make_shared<Volume>(Dims{4, 1, 1}, 1);
    const float values[] = {-1.0f, -1.0f, 1.0f, 1.0f};
    std::copy(std::begin(values), std::end(values), v->floats().begin());
    OsMesaContext context(8, 8);
    VolumeRenderer r(context);
    r.set_scene(test::live_scene(v, spec, 1));
    for (float out_weight : {1e4f, -1e4f}) {
        WeightSet w{.material_id = 1,
                    .version = out_weight > 0 ? 1u : 2u,
                    .inputs = 1,
                    .hidden = 1,
                    .w1 = {1e4f},
                    .b1 = {0.0f},
                    .w2 = {out_weight},
                    .b2 = -0.5f * out_weight,
                    .box = {}};
        ASSERT_TRUE(r.update_weights(w));
        const auto p = r.render_probability_slice(0);
        // value -1: hidden sig(-1e4) = 0, output sig(-0.5 * w2); value +1: sig(+0.5 * w2).
        const float low = out_weight > 0 ? 0.0f : 1.0f;
        for (int x = 0; x < 4; ++x) {
            ASSERT_FALSE(std::isnan(p[x])) << x;
            EXPECT_NEAR(p[x], x < 2 ? low : 1.0f - low, 1e-6f) << "x " << x << " w2 " << out_weight;
            EXPECT_TRUE(p[x] >= 0.0f && p[x] <= 1.0f);
        }
    }
}

}  // namespace
}  // namespace volpaint
