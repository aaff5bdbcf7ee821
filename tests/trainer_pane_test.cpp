// The trainer's 3-D pane (trainer/window/pane_renderer.h) in a real OSMesa context: its framebuffer
// image is the renderer's own picture of the same scene, camera and weights, and new weights
// from the engine change it.
#include <chrono>
#include <memory>

#include <gtest/gtest.h>

#include "common/volume/phantom.h"
#include "renderer/osmesa_context.h"
#include "renderer/scene_builder.h"
#include "renderer/shader_generator.h"
#include "trained_engine.h"
#include "trainer/engine/engine_scene.h"
#include "trainer/window/pane_mode.h"
#include "trainer/window/pane_renderer.h"

namespace volpaint {
namespace {

constexpr int kWidth = 48, kHeight = 40;

struct PaneFixture {
    std::shared_ptr<const Volume> volume =
        std::make_shared<const Volume>(make_head_phantom(24, 5).volume);
    std::unique_ptr<Engine> engine = test::trained_engine(volume);
    OsMesaContext context{kWidth, kHeight};
    PaneRenderer pane{context.gl()};

    std::vector<std::uint8_t> pane_image() {
        pane.follow(*engine);
        pane.render(kWidth, kHeight, false);
        GLint bound = -1;
        context.gl().GetIntegerv(GL_FRAMEBUFFER_BINDING, &bound);
        EXPECT_EQ(bound, 0) << "the host's framebuffer stays bound";
        return pane.read_rgb();
    }
};

bool shows_something(const std::vector<std::uint8_t>& rgb) {
    for (std::uint8_t c : rgb)
        if (c > 40) return true;  // brighter than the background anywhere
    return false;
}

TEST(TrainerPane, FramebufferImageEqualsTheRenderersDirectRender) {
    PaneFixture f;
    const auto from_pane = f.pane_image();

    VolumeRenderer direct(f.context);
    const auto weights = f.engine->weights();
    const protocol::Scene scene = engine_scene(*f.engine);
    direct.set_scene(build_render_scene(
        scene, f.volume, weights,
        max_live_hidden(direct.fragment_uniform_vectors(), scene.spec.input_count())));
    for (const WeightSet& w : weights) direct.update_weights(w);
    direct.render(f.pane.view().camera, f.pane.settings());
    const auto own = direct.read_rgb();

    ASSERT_EQ(from_pane.size(), std::size_t(kWidth * kHeight * 3));
    EXPECT_TRUE(shows_something(from_pane));
    EXPECT_EQ(from_pane, own);
}

TEST(TrainerPane, NewWeightsFromTheEngineChangeTheImage) {
    PaneFixture f;
    const auto before = f.pane_image();
    f.pane.follow(*f.engine);
    EXPECT_FALSE(f.pane.stale()) << "the same weights again change nothing";

    const Dims d = f.volume->dims();
    f.engine->paint(Stroke{
        .axis = 2, .center = {d.x / 4, d.y / 4, d.z / 2}, .radius = 4, .paint = Paint::Material});
    const std::uint64_t version = f.engine->version();
    f.engine->start_training();
    ASSERT_TRUE(f.engine->wait_for_new_weights(version + 3, std::chrono::seconds(30)));
    f.engine->pause_training();
    f.engine->refresh_weights();
    f.pane.follow(*f.engine);
    EXPECT_TRUE(f.pane.stale());
    f.pane.render(kWidth, kHeight, false);
    EXPECT_EQ(f.pane.weight_version(), f.engine->version());
    EXPECT_NE(f.pane.read_rgb(), before);
}

// A frame drawn a few rows per call, as the pane does on a slow GL, is the frame drawn at once.
TEST(TrainerPane, RowByRowFrameEqualsTheWholeFrame) {
    PaneFixture f;
    const auto whole = f.pane_image();
    int calls = 0;
    while (!f.pane.render_rows(kWidth, kHeight, 0.0)) ++calls;  // no budget: the fewest rows
    EXPECT_EQ(calls, (kHeight - 8) / 4) << "8 rows first, then one 4-row block a call";
    EXPECT_EQ(f.pane.read_rgb(), whole);
    EXPECT_FALSE(f.pane.drawing_rows());
}

// A volume opened from the window comes with a new engine whose scene may read the same (spec,
// materials): the pane must still take the new volume.
TEST(TrainerPane, AnotherEnginesVolumeReplacesTheScene) {
    PaneFixture f;
    const auto first = f.pane_image();
    auto other =
        test::trained_engine(std::make_shared<const Volume>(make_head_phantom(16, 5).volume));
    f.pane.follow(*other);
    EXPECT_TRUE(f.pane.stale());
    f.pane.render(kWidth, kHeight, false);
    EXPECT_NE(f.pane.read_rgb(), first);
}

TEST(TrainerPane, ThreeDViewFlagNamesWhatItTakes) {
    EXPECT_EQ(parse_pane_mode("on"), PaneMode::On);
    EXPECT_EQ(parse_pane_mode("off"), PaneMode::Off);
    EXPECT_EQ(parse_pane_mode("auto"), PaneMode::Auto);
    try {
        parse_pane_mode("yes");
        FAIL() << "'yes' was taken";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "--3d-view: expected on, off or auto, got 'yes'");
    }
}

}  // namespace
}  // namespace volpaint
