// Where to paint next: the score prefers probabilities near 0.5 (and disagreement) far from paint
// but near where the material could be (p >= 0.5 or its paint), never in the air far from both,
// and the ranking puts the top suggestion on such a spot.
#include <gtest/gtest.h>

#include <algorithm>

#include "trainer/corrective/suggestions.h"

namespace volpaint {
namespace {

struct Scene {
    Dims dims{32, 32, 32};
    std::vector<float> p;
    PaintLayer paint{dims};
    Scene() : p(std::size_t(dims.count()), 0.02f) {}
    std::size_t at(std::int64_t x, std::int64_t y, std::int64_t z) const {
        return std::size_t((z * dims.y + y) * dims.x + x);
    }
    void cube(std::int64_t x0, std::int64_t y0, std::int64_t z0, std::int64_t side, float value) {
        for (std::int64_t z = z0; z < z0 + side; ++z)
            for (std::int64_t y = y0; y < y0 + side; ++y)
                for (std::int64_t x = x0; x < x0 + side; ++x) p[at(x, y, z)] = value;
    }
};

TEST(Suggestions, ScorePrefersUnsureVoxelsFarFromPaint) {
    Scene s;
    s.paint.apply({.axis = 2, .center = {4, 4, 4}, .radius = 3, .paint = Paint::Material}, 0);
    s.p[s.at(5, 4, 4)] = 0.5f;     // unsure, next to the paint
    s.p[s.at(28, 28, 28)] = 0.5f;  // unsure, far away
    s.p[s.at(28, 4, 28)] = 0.95f;  // sure, far away
    const SuggestionOptions o;
    const auto score = suggestion_scores(s.p, {}, s.paint, o);
    EXPECT_GT(score[s.at(28, 28, 28)], score[s.at(5, 4, 4)]);
    EXPECT_GT(score[s.at(28, 28, 28)], score[s.at(28, 4, 28)]);
    EXPECT_FLOAT_EQ(score[s.at(28, 28, 28)], 1.0f);
    EXPECT_GT(score[s.at(5, 4, 4)], 0.0f);  // near paint counts less, not nothing
}

TEST(Suggestions, DisagreementCountsLikeUncertainty) {
    Scene s;
    s.cube(21, 16, 16, 8, 0.9f);  // the material, its border one voxel from (20, 20, 20)
    std::vector<float> q = s.p;
    q[s.at(20, 20, 20)] = 0.98f;  // both sure, of opposite answers
    const auto score = suggestion_scores(s.p, q, s.paint, {});
    EXPECT_GT(score[s.at(20, 20, 20)], 0.8f);
    EXPECT_LT(score[s.at(10, 20, 20)], 0.1f);
}

TEST(Suggestions, DoubtFarFromTheMaterialAndItsPaintScoresNothing) {
    Scene s;
    s.cube(4, 4, 4, 6, 0.9f);      // the material, in one corner
    s.cube(24, 24, 24, 4, 0.45f);  // unsure, in the air across the volume
    s.p[s.at(11, 6, 6)] = 0.4f;    // unsure, by the material's border
    const SuggestionOptions o;
    const auto score = suggestion_scores(s.p, {}, s.paint, o);
    EXPECT_EQ(score[s.at(26, 26, 26)], 0.0f);
    EXPECT_GT(score[s.at(11, 6, 6)], 0.5f);
    for (const Suggestion& g : rank_suggestions(score, s.p, s.dims, o))
        EXPECT_LT(g.voxel[0], 24) << "a suggestion in the air at " << g.voxel[0] << " "
                                  << g.voxel[1] << " " << g.voxel[2];
}

TEST(Suggestions, WithNothingPredictedTheMaterialPaintAnchors) {
    Scene s;  // nothing reaches p >= 0.5 yet
    s.paint.apply({.axis = 2, .center = {6, 16, 16}, .radius = 2, .paint = Paint::Material}, 0);
    s.cube(12, 14, 14, 4, 0.4f);  // unsure, a few voxels from the paint
    s.cube(26, 14, 14, 4, 0.4f);  // as unsure, twenty voxels from it
    const SuggestionOptions o;
    const auto ranked = rank_suggestions(suggestion_scores(s.p, {}, s.paint, o), s.p, s.dims, o);
    ASSERT_FALSE(ranked.empty());
    EXPECT_GE(ranked.front().voxel[0], 12);
    EXPECT_LT(ranked.front().voxel[0], 16);
    for (const Suggestion& g : ranked) EXPECT_LT(g.voxel[0], 26);
}

TEST(Suggestions, NothingPredictedNorPaintedMaterialSuggestsNothing) {
    Scene s;
    s.cube(12, 12, 12, 6, 0.45f);  // unsure, but nothing says the material is near
    s.paint.apply({.axis = 2, .center = {14, 14, 14}, .radius = 3, .paint = Paint::Background}, 0);
    const SuggestionOptions o;
    const auto score = suggestion_scores(s.p, {}, s.paint, o);
    EXPECT_EQ(*std::max_element(score.begin(), score.end()), 0.0f);
    EXPECT_TRUE(rank_suggestions(score, s.p, s.dims, o).empty());
}

TEST(Suggestions, TheTopSuggestionLiesInTheUnsureRegionFarFromPaint) {
    Scene s;
    s.cube(8, 8, 8, 16, 0.99f);             // what the network calls material
    for (std::int64_t z = 10; z < 22; ++z)  // painted all through its middle
        s.paint.apply({.axis = 2, .center = {16, 16, z}, .radius = 3, .paint = Paint::Material}, 0);
    s.cube(14, 14, 14, 5, 0.5f);  // unsure, but among the paint
    s.cube(20, 9, 18, 4, 0.5f);   // unsure and away from it
    const SuggestionOptions o;
    const auto ranked = rank_suggestions(suggestion_scores(s.p, {}, s.paint, o), s.p, s.dims, o);
    ASSERT_FALSE(ranked.empty());
    const auto& v = ranked.front().voxel;
    EXPECT_GE(v[0], 20);
    EXPECT_LT(v[0], 24);
    EXPECT_GE(v[1], 9);
    EXPECT_LT(v[1], 13);
    EXPECT_GE(v[2], 18);
    EXPECT_LT(v[2], 22);
    for (std::size_t i = 1; i < ranked.size(); ++i) EXPECT_GE(ranked[i - 1].score, ranked[i].score);
}

}  // namespace
}  // namespace volpaint
