#include "common/classify/classify.h"

#include <cmath>

#include <gtest/gtest.h>

#include "common/classify/plan.h"
#include "common/features/feature_spec_text.h"
#include "common/features/features.h"
#include "common/features/normalisation.h"
#include "common/learning/network.h"
#include "synthetic_samples.h"

namespace volpaint {

namespace {

Volume random_volume(Dims d, int channels, std::uint64_t seed, float scale = 100.0f) {
    Volume v(d, channels, Spacing{1.0f, 1.5f, 0.75f});
    SplitMix64 rng(seed);
    // Smooth-ish content plus noise, so gradients and neighbours matter.
    std::size_t i = 0;
    for (int z = 0; z < d.z; ++z)
        for (int y = 0; y < d.y; ++y)
            for (int x = 0; x < d.x; ++x)
                for (int c = 0; c < channels; ++c, ++i)
                    v.floats()[i] = scale * (std::sin(0.4f * x + c) + std::cos(0.3f * y * (c + 1)) +
                                             0.5f * std::sin(0.5f * z) + 0.5f * rng.unit());
    return v;
}

WeightSet random_weights(const Volume& v, const FeatureSpec& spec, int hidden, std::uint64_t seed) {
    Network net(spec.input_count(), hidden, seed);
    SplitMix64 rng(seed + 1);
    for (auto& p : net.parameters()) p = rng.uniform(-1.5f, 1.5f);
    return net.export_folded(normalisation_from_volume(v, spec));
}

struct Case {
    const char* name;
    FeatureSpec spec;
    int hidden;
};

FeatureSpec most_encodings(FeatureSpec spec) {
    spec.position_frequencies = FeatureSpec::kMaxPositionFrequencies;
    return spec;
}

const Case kCases[] = {
    {"paper11", FeatureSpec::paper_scalar(), 8},
    {"value", parse_feature_spec("value"), 4},
    {"value_grad", parse_feature_spec("value,gradient"), 5},
    {"scalar12", parse_feature_spec("value,gradient,n12,position"), 20},
    {"neighbours_only", parse_feature_spec("n6"), 3},
    {"rgb24", FeatureSpec::paper_rgb(6), 8},
    {"paper11_squared", FeatureSpec::paper_squared_scalar(), 8},
    {"squared_only", parse_feature_spec("value,position2"), 4},
    {"rgb42", FeatureSpec::paper_rgb(12), 12},
    {"paper11_squared_encoded", most_encodings(FeatureSpec::paper_squared_scalar()), 8},
    {"encoded_only", parse_feature_spec("posenc2"), 3},
};

std::vector<Kernel> kernels() {
    std::vector<Kernel> k = {Kernel::Avx2};
    if (best_kernel_name() == "avx512") k.push_back(Kernel::Avx512);
    return k;
}

}  // namespace

TEST(Classify, VolumeMatchesTheScalarReferenceWithin1Over255) {
    const Dims dims{21, 13, 7};  // odd sizes: vector tails and clamped borders everywhere
    for (const Case& c : kCases) {
        const Volume v = random_volume(dims, c.spec.channels, 4);
        const WeightSet w = random_weights(v, c.spec, c.hidden, 9);
        std::vector<float> ref(dims.count());
        classify_volume_reference(v, c.spec, w, ref);
        double spread = 0;
        for (float p : ref) spread += std::abs(p - ref[0]);
        EXPECT_GT(spread / ref.size(), 0.01) << c.name << ": a constant answer proves nothing";
        for (Kernel k : kernels())
            for (int threads : {1, 3}) {
                std::vector<float> fast(dims.count());
                std::vector<std::uint8_t> bytes(dims.count());
                classify_volume(v, c.spec, w, fast, {threads, k});
                classify_volume(v, c.spec, w, std::span<std::uint8_t>(bytes), {threads, k});
                float worst = 0;
                for (std::size_t i = 0; i < ref.size(); ++i) {
                    worst = std::max(worst, std::abs(fast[i] - ref[i]));
                    ASSERT_LE(std::abs(bytes[i] - ref[i] * 255.0f), 1.0f) << c.name << " at " << i;
                }
                EXPECT_LE(worst, 1.0f / 255.0f) << c.name;
                EXPECT_LE(worst, 1e-4f) << c.name << " (the kernel is far better than required)";
            }
    }
}

// Wide rows make the whole-volume walk split y into several blocks (the last one short), and
// colour planes enter the ring block by block: both must still match the reference.
TEST(Classify, BlocksOfRowsMatchTheReference) {
    const Dims dims{1500, 29, 6};
    for (const Case& c : {kCases[0], kCases[8]}) {
        const Volume v = random_volume(dims, c.spec.channels, 5);
        const WeightSet w = random_weights(v, c.spec, c.hidden, 11);
        std::vector<float> ref(dims.count()), fast(dims.count());
        classify_volume_reference(v, c.spec, w, ref);
        for (int threads : {1, 2}) {
            classify_volume(v, c.spec, w, fast, {threads});
            float worst = 0;
            for (std::size_t i = 0; i < ref.size(); ++i)
                worst = std::max(worst, std::abs(fast[i] - ref[i]));
            EXPECT_LE(worst, 1e-4f) << c.name << " with " << threads << " thread(s)";
        }
    }
}

TEST(Classify, SlicesOnEveryAxisMatchTheVolume) {
    const Dims dims{11, 9, 6};
    for (const Case& c : kCases) {
        const Volume v = random_volume(dims, c.spec.channels, 5);
        const WeightSet w = random_weights(v, c.spec, c.hidden, 3);
        std::vector<float> ref(dims.count());
        classify_volume_reference(v, c.spec, w, ref);
        auto at = [&](std::int64_t x, std::int64_t y, std::int64_t z) {
            return ref[(z * dims.y + y) * dims.x + x];
        };
        std::vector<float> s2(dims.x * dims.y), s1(dims.x * dims.z), s0(dims.y * dims.z);
        std::vector<std::uint8_t> b0(dims.y * dims.z);
        classify_slice(v, c.spec, w, 2, 4, s2);
        classify_slice(v, c.spec, w, 1, 8, s1);
        for (int y = 0; y < dims.y; ++y)
            for (int x = 0; x < dims.x; ++x)
                EXPECT_NEAR(s2[y * dims.x + x], at(x, y, 4), 1e-4) << c.name;
        for (int z = 0; z < dims.z; ++z)
            for (int x = 0; x < dims.x; ++x)
                EXPECT_NEAR(s1[z * dims.x + x], at(x, 8, z), 1e-4) << c.name;
        // Slices normal to x run along y (a path of their own): the border and an inner one.
        for (const int x : {0, 7}) {
            classify_slice(v, c.spec, w, 0, x, s0);
            classify_slice(v, c.spec, w, 0, x, std::span<std::uint8_t>(b0));
            for (int z = 0; z < dims.z; ++z)
                for (int y = 0; y < dims.y; ++y) {
                    EXPECT_NEAR(s0[z * dims.y + y], at(x, y, z), 1e-4) << c.name << " x " << x;
                    EXPECT_LE(std::abs(b0[z * dims.y + y] - at(x, y, z) * 255), 1.0f);
                }
        }
    }
}

// A position box (common/features/position_box.h) inside the volume on every axis: the fast
// kernels, the slices and the reference clamp positions into it alike.
TEST(Classify, APositionBoxIsClampedAlikeEverywhere) {
    const Dims dims{21, 13, 7};
    for (const Case& c : kCases) {
        if (!c.spec.position && !c.spec.position_squared && c.spec.position_frequencies == 0)
            continue;
        const Volume v = random_volume(dims, c.spec.channels, 6);
        WeightSet w = random_weights(v, c.spec, c.hidden, 12);
        w.box = {{0.2f, 0.3f, 0.0f}, {0.7f, 0.6f, 0.5f}};
        std::vector<float> ref(dims.count()), fast(dims.count()), s0(dims.y * dims.z);
        classify_volume_reference(v, c.spec, w, ref);
        for (Kernel k : kernels()) {
            classify_volume(v, c.spec, w, fast, {1, k});
            for (std::size_t i = 0; i < ref.size(); ++i)
                ASSERT_NEAR(fast[i], ref[i], 1e-4) << c.name << " at " << i;
        }
        classify_slice(v, c.spec, w, 0, 20, s0);  // runs along y: the other kernel path
        for (int z = 0; z < dims.z; ++z)
            for (int y = 0; y < dims.y; ++y)
                ASSERT_NEAR(s0[z * dims.y + y], ref[(z * dims.y + y) * dims.x + 20], 1e-4)
                    << c.name;
    }
}

// Past the box, a voxel is classified as the box's face would be with its own intensity: on a
// volume of one value, the probability stops changing along an axis once the box ends.
TEST(Classify, PastThePositionBoxTheNetworkSeesTheBoxFace) {
    const Dims dims{20, 6, 5};
    Volume v(dims, 1, Spacing{1, 1, 1});
    std::fill(v.floats().begin(), v.floats().end(), 40.0f);
    const FeatureSpec spec = kCases[9].spec;  // position, its square and 8 octaves of encodings
    WeightSet w = random_weights(random_volume(dims, 1, 7), spec, 8, 13);
    const WeightSet unclamped = w;
    w.box = {{0.0f, 0.0f, 0.0f}, {0.5f, 1.0f, 1.0f}};  // x up to i = 9.5 of 0..19
    std::vector<float> p(dims.count()), free(dims.count());
    classify_volume(v, spec, w, p);
    classify_volume(v, spec, unclamped, free);
    const auto at = [&](const std::vector<float>& q, int x) {
        return q[(2 * dims.y + 3) * dims.x + x];
    };
    const float face = at(p, 10);  // normalised 10 / 19 is past 0.5: clamped to the face
    float spread_free = 0;
    for (int x = 10; x < dims.x; ++x) {
        EXPECT_NEAR(at(p, x), face, 1e-5) << x;
        spread_free = std::max(spread_free, std::abs(at(free, x) - at(free, 10)));
    }
    EXPECT_GT(spread_free, 1e-3)
        << "without the box the same voxels differ: the test would pass anyway";
    for (int x = 0; x <= 9; ++x) EXPECT_NEAR(at(p, x), at(free, x), 1e-5) << "inside the box " << x;
}

TEST(Classify, OneVoxelThickAndExtremeValues) {
    const FeatureSpec spec = FeatureSpec::paper_scalar();
    for (float scale : {1e-6f, 1e6f, 1e30f}) {
        const Volume v = random_volume({1, 17, 5}, 1, 2, scale);
        const WeightSet w = random_weights(v, spec, 8, 1);
        std::vector<float> ref(v.dims().count()), fast(v.dims().count());
        classify_volume_reference(v, spec, w, ref);
        classify_volume(v, spec, w, fast);
        for (std::size_t i = 0; i < ref.size(); ++i) EXPECT_NEAR(fast[i], ref[i], 1e-3) << scale;
    }
}

// Pre-activations far past where exp overflows float (|a| of hundreds): every kernel gives the
// saturated sigmoid, 0 or 1, as the reference does, never NaN.
TEST(Classify, SaturatedUnitsGiveZeroOrOneNotNaN) {
    const Dims dims{21, 5, 4};
    const FeatureSpec spec = FeatureSpec::recommended_scalar();
    const Volume v = random_volume(dims, 1, 8);
    for (const float bias : {-500.0f, -150.0f, 150.0f, 500.0f}) {
        WeightSet w = random_weights(v, spec, 8, 14);
        w.b1[0] = bias;  // one hidden unit saturated at every voxel
        w.b1[1] = -bias;
        for (const float out_bias : {0.0f, bias}) {  // the output too, or not
            w.b2 = out_bias;
            std::vector<float> ref(dims.count()), fast(dims.count());
            classify_volume_reference(v, spec, w, ref);
            for (Kernel k : kernels()) {
                classify_volume(v, spec, w, fast, {1, k});
                for (std::size_t i = 0; i < ref.size(); ++i)
                    ASSERT_NEAR(fast[i], ref[i], 1e-4) << bias << " " << out_bias << " at " << i;
            }
        }
    }
}

// The workspaces fold a row's position inputs from per-axis tables looked up by voxel index; a
// position between voxels is computed from the inputs themselves, and the two agree.
TEST(Classify, FoldedBiasesBetweenVoxelsMatchTheTables) {
    const Dims dims{9, 13, 7};
    const FeatureSpec spec = most_encodings(FeatureSpec::paper_squared_scalar());
    const Volume v = random_volume(dims, 1, 10);
    const detail::Plan plan = detail::make_plan(v, spec, random_weights(v, spec, 8, 15));
    ASSERT_EQ(plan.axis_bias[1].extent, dims.y);
    ASSERT_EQ(plan.axis_bias[2].extent, dims.z);
    std::vector<float> tabled(plan.hidden_padded), computed(plan.hidden_padded);
    for (std::int64_t y = 0; y < dims.y; ++y) {
        const float py = normalised_position(static_cast<float>(y), dims.y);
        const float pz = normalised_position(3.0f, dims.z);
        detail::fold_fixed_inputs(plan, {0.0f, py, pz}, tabled);
        detail::fold_fixed_inputs(plan, {0.0f, std::nextafter(py, 2.0f), pz}, computed);
        for (int h = 0; h < plan.hidden_padded; ++h)
            EXPECT_NEAR(tabled[h], computed[h], 1e-3f * (1.0f + std::abs(tabled[h]))) << y;
    }
}

TEST(Classify, MismatchesAreRejectedWithAReason) {
    const Volume v = random_volume({4, 4, 4}, 1, 1);
    const FeatureSpec spec = FeatureSpec::paper_scalar();
    const WeightSet w = random_weights(v, spec, 4, 1);
    std::vector<float> out(63);
    EXPECT_THROW(classify_volume(v, spec, w, out), std::invalid_argument);
    out.resize(64);
    EXPECT_THROW(classify_volume(v, FeatureSpec::paper_rgb(6), w, out), std::invalid_argument);
    FeatureSpec fewer = spec;
    fewer.position = false;
    EXPECT_THROW(classify_volume(v, fewer, w, out), std::invalid_argument);
    EXPECT_THROW(classify_slice(v, spec, w, 2, 4, std::span<float>(out).first(16)),
                 std::invalid_argument);
    EXPECT_THROW(classify_slice(v, spec, w, 3, 0, std::span<float>(out).first(16)),
                 std::invalid_argument);
}

}  // namespace volpaint
