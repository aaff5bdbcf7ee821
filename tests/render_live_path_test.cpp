// The live material's two paths (renderer/live_path.h): re-baked on the CPU at each weight
// version it renders like the shader network does; auto measures both and keeps one.
#include <gtest/gtest.h>

#include "render_fixtures.h"
#include "render_view.h"
#include "renderer/band_network.h"
#include "renderer/live_path.h"
#include "renderer/volume_renderer.h"

namespace volpaint {
namespace {

struct Fixture : test::RenderView {
    std::shared_ptr<const Volume> volume = test::small_head(32);
    FeatureSpec spec = FeatureSpec::paper_scalar();

    // Shows the live material and returns its weights (not yet sent): a band of values.
    WeightSet band_scene() {
        WeightSet w = make_band_network(spec, 70, 135, 6);
        renderer.set_scene(test::live_scene(volume, spec, w.hidden, 0.3f));
        return w;
    }
};

double coverage(const std::vector<std::uint8_t>& img) {
    return test::coverage(img, 40);
}

TEST(LivePath, BakedOnTheCpuItRendersLikeTheShaderNetwork) {
    Fixture f;
    WeightSet w = f.band_scene();
    f.renderer.update_weights(w);
    const auto shader = f.render();
    f.renderer.set_live_path(LivePath::Bake);
    EXPECT_EQ(f.renderer.live_path(), LivePath::Bake);
    const auto baked = f.render();
    EXPECT_GT(coverage(shader), 0.2);
    // Baked classifies voxel centres and interpolates probability; the shader classifies
    // interpolated inputs: silhouettes move by up to a voxel, so compare coverage and brightness.
    EXPECT_NEAR(coverage(baked), coverage(shader), 0.1 * coverage(shader));
    EXPECT_NEAR(test::mean_brightness(baked), test::mean_brightness(shader),
                0.1 * test::mean_brightness(shader));
    EXPECT_EQ(f.renderer.weight_version(), w.version);
}

TEST(LivePath, EachNewVersionIsBakedWithoutANewProgram) {
    Fixture f;
    f.renderer.set_live_path(LivePath::Bake);
    WeightSet w = f.band_scene();
    const auto empty = f.render();  // no weights yet: nothing shows
    EXPECT_LT(coverage(empty), 0.01);
    ASSERT_TRUE(f.renderer.update_weights(w));
    const auto first = f.render();
    const int programs = f.renderer.counters().program_builds;
    const int uploads = f.renderer.counters().texture_uploads;
    WeightSet wider = make_band_network(f.spec, 40, 200, 6);
    wider.version = w.version + 1;
    ASSERT_TRUE(f.renderer.update_weights(wider));
    EXPECT_FALSE(f.renderer.update_weights(wider));  // the same version again: nothing to do
    const auto second = f.render();
    EXPECT_EQ(f.renderer.counters().program_builds, programs);
    EXPECT_EQ(f.renderer.counters().texture_uploads, uploads + 1);  // the live bake only
    EXPECT_GT(coverage(second), coverage(first));                   // the wider band shows more
    EXPECT_EQ(f.renderer.weight_version(), wider.version);
}

TEST(LivePath, AutoMeasuresBothPathsThenKeepsOne) {
    Fixture f;
    f.renderer.set_live_path(LivePath::Auto);
    WeightSet w = f.band_scene();
    for (int i = 0; i < 3; ++i) f.render();  // no weights: nothing to measure
    EXPECT_EQ(f.renderer.live_path(), LivePath::Shader);
    EXPECT_EQ(f.renderer.live_path_decision(), "");
    f.renderer.update_weights(w);
    bool saw_bake = false;
    for (int i = 0; i < 12 && f.renderer.live_path_decision().empty(); ++i) {
        saw_bake |= f.renderer.live_path() == LivePath::Bake;
        if (i % 2) {  // new versions arrive meanwhile, as while training
            ++w.version;
            f.renderer.update_weights(w);
        }
        f.render();
    }
    EXPECT_TRUE(saw_bake);
    const std::string decision = f.renderer.live_path_decision();
    ASSERT_FALSE(decision.empty());
    EXPECT_EQ(decision.rfind(to_string(f.renderer.live_path()), 0), 0u) << decision;
    EXPECT_NE(decision.find("measured: shader"), std::string::npos) << decision;
    const LivePath kept = f.renderer.live_path();
    for (int i = 0; i < 3; ++i) f.render();
    EXPECT_EQ(f.renderer.live_path(), kept);
}

// The shader path measured cheaper while weights changed at every frame (each version a slow
// bake); once they stand still its baked frames alone are cheaper, and auto turns to them until
// the next version.
TEST(LivePath, AutoTurnsToBakingWhenWeightsStandStillAndBackWhenTheyStream) {
    LivePathTrial trial;
    for (int i = 0; i < 4; ++i) trial.frame(100);  // the shader path: 100 ms a frame
    ASSERT_EQ(trial.current(), LivePath::Bake);
    for (int i = 0; i < 4; ++i) {
        trial.bake(500);  // each version's bake: 500 ms
        trial.frame(30);  // a baked frame: 30 ms
    }
    ASSERT_TRUE(trial.decided());
    EXPECT_EQ(trial.current(), LivePath::Shader);  // 500 + 30 against 100
    trial.weights_still_for(3);
    EXPECT_EQ(trial.current(), LivePath::Shader);  // not settled yet
    trial.weights_still_for(10);
    EXPECT_EQ(trial.current(), LivePath::Bake);
    EXPECT_NE(trial.summary().find("stand still"), std::string::npos) << trial.summary();
    trial.weights_still_for(0);  // a new version
    EXPECT_EQ(trial.current(), LivePath::Shader);
    // A path settled for a reason stays.
    LivePathTrial settled;
    settled.settle(LivePath::Shader, "a reason");
    settled.weights_still_for(50);
    EXPECT_EQ(settled.current(), LivePath::Shader);
}

TEST(LivePath, ParsesItsNames) {
    EXPECT_EQ(parse_live_path("shader"), LivePath::Shader);
    EXPECT_EQ(parse_live_path("bake"), LivePath::Bake);
    EXPECT_EQ(parse_live_path("auto"), LivePath::Auto);
    EXPECT_THROW(parse_live_path("gpu"), std::invalid_argument);
}

}  // namespace
}  // namespace volpaint
