#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "common/volume/phantom.h"
#include "tests/volume_values.h"

namespace volpaint {
namespace {

struct Counts {
    double tp = 0, fp = 0, fn = 0;
    double dice() const { return 2 * tp / (2 * tp + fp + fn); }
};

// The best possible 1-D transfer function, fitted on the truth itself: every value bin is called
// "target" when more of its voxels are target than not. No 1-D curve a user draws can do better.
Counts best_1d_transfer_function(const Phantom& p) {
    std::array<double, 256> target{}, other{};
    const auto& v = test::values_of(p.volume);
    const int c = p.volume.channels();
    for (std::size_t i = 0; i < p.truth.data().size(); ++i) {
        const auto bin = static_cast<std::size_t>(std::clamp(v[i * c], 0.0f, 255.0f));
        (p.truth.data()[i] ? target : other)[bin] += 1;
    }
    Counts counts;
    for (std::size_t b = 0; b < 256; ++b) {
        if (target[b] > other[b]) {
            counts.tp += target[b];
            counts.fp += other[b];
        } else {
            counts.fn += target[b];
        }
    }
    return counts;
}

// Value plus the mean absolute difference to the 6 face neighbours (texture), thresholded.
Counts value_and_texture_rule(const Phantom& p, float lo, float hi, float max_roughness) {
    const Volume& v = p.volume;
    const Dims d = v.dims();
    Counts counts;
    for (std::int64_t z = 1; z < d.z - 1; ++z)
        for (std::int64_t y = 1; y < d.y - 1; ++y)
            for (std::int64_t x = 1; x < d.x - 1; ++x) {
                const float c = v.at(x, y, z);
                const float rough =
                    (std::abs(v.at(x + 1, y, z) - c) + std::abs(v.at(x - 1, y, z) - c) +
                     std::abs(v.at(x, y + 1, z) - c) + std::abs(v.at(x, y - 1, z) - c) +
                     std::abs(v.at(x, y, z + 1) - c) + std::abs(v.at(x, y, z - 1) - c)) /
                    6;
                const bool called = c >= lo && c <= hi && rough <= max_roughness;
                const bool truth = p.truth.at(x, y, z) != 0;
                counts.tp += called && truth;
                counts.fp += called && !truth;
                counts.fn += !called && truth;
            }
    return counts;
}

TEST(Phantom, ReproducibleBySeedAndDifferentAcrossSeeds) {
    const Phantom a = make_head_phantom(32, 7), b = make_head_phantom(32, 7),
                  c = make_head_phantom(32, 8);
    EXPECT_EQ(test::values_of(a.volume), test::values_of(b.volume));
    EXPECT_EQ(a.truth.data(), b.truth.data());
    EXPECT_NE(test::values_of(a.volume), test::values_of(c.volume));
    EXPECT_EQ(test::values_of(make_rgb_phantom(24, 1).volume),
              test::values_of(make_rgb_phantom(24, 1).volume));
}

TEST(Phantom, HeadCannotBeSeparatedByValueAloneButCanWithTexture) {
    const Phantom p = make_head_phantom(64, 1);
    const double brain_fraction = double(p.truth.count_nonzero()) / p.truth.data().size();
    EXPECT_GT(brain_fraction, 0.08);
    EXPECT_LT(brain_fraction, 0.30);
    const Counts one_d = best_1d_transfer_function(p);
    // The shell shares the brain's values: the best 1-D transfer function either keeps the shell
    // (false positives) or loses brain; its Dice stays below 0.8.
    EXPECT_LT(one_d.dice(), 0.80) << "best 1-D Dice " << one_d.dice();
    double best_texture_dice = 0;
    for (float roughness : {4.0f, 6.0f, 8.0f, 10.0f})
        best_texture_dice =
            std::max(best_texture_dice, value_and_texture_rule(p, 55, 145, roughness).dice());
    EXPECT_GT(best_texture_dice, 0.85) << "value + texture Dice " << best_texture_dice;
    std::printf("head phantom 64^3: best 1-D Dice %.3f, value+texture rule Dice %.3f\n",
                one_d.dice(), best_texture_dice);
}

TEST(Phantom, RgbTargetAndDistractorShareAColour) {
    const Phantom p = make_rgb_phantom(48, 2);
    EXPECT_EQ(p.volume.channels(), 3);
    // Mean colour of target and of the rest of the non-ice voxels agree within a few levels.
    std::array<double, 3> target{}, distractor{};
    double nt = 0, nd = 0;
    const std::vector<float> values = test::values_of(p.volume);
    for (std::size_t i = 0; i < p.truth.data().size(); ++i) {
        const float* rgb = &values[i * 3];
        const bool tissue = rgb[2] < 180;  // ice is pale blue-white
        if (!tissue) continue;
        auto& sum = p.truth.data()[i] ? target : distractor;
        (p.truth.data()[i] ? nt : nd) += 1;
        for (int c = 0; c < 3; ++c) sum[c] += rgb[c];
    }
    ASSERT_GT(nt, 1000);
    ASSERT_GT(nd, 1000);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(target[c] / nt, distractor[c] / nd, 6.0);
    const Counts one_d = best_1d_transfer_function(p);  // on red alone
    EXPECT_LT(one_d.dice(), 0.80);
}

}  // namespace
}  // namespace volpaint
