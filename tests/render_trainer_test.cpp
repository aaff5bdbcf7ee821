// The renderer fed by a real protocol::Server on 127.0.0.1: the scene arrives, the volume is
// fetched (no local copy) or taken from a local one with the same hash, a frozen material is
// baked, and a new weight generation uploads uniforms only.
#include <chrono>
#include <functional>
#include <thread>

#include <gtest/gtest.h>

#include "protocol/server.h"
#include "render_fixtures.h"
#include "renderer/band_network.h"
#include "renderer/frame_loop.h"
#include "renderer/osmesa_context.h"
#include "renderer/trainer_weight_source.h"

namespace volpaint {
namespace {

protocol::ServerOptions quiet_local_server() {
    protocol::ServerOptions o;
    o.listen = {"127.0.0.1", 0};  // any free port
    o.log = [](const std::string&) {};
    return o;
}

struct TrainerFixture {
    std::shared_ptr<const Volume> volume = test::small_head(24);
    FeatureSpec spec = FeatureSpec::paper_scalar();
    protocol::Server server{quiet_local_server()};
    OsMesaContext context{48, 48};
    VolumeRenderer renderer{context};
    std::ostringstream log;

    TrainerFixture() {
        protocol::Scene scene;
        scene.version = 1;
        scene.volume = protocol::identify_volume(*volume);
        scene.spec = spec;
        scene.materials = {{.id = 1,
                            .style = {"skull", {0.9f, 0.9f, 0.8f}, 0.2f, {}},
                            .frozen = true,
                            .hidden = 4},
                           {.id = 2,
                            .style = {"scalp", {1.0f, 0.6f, 0.4f}, 0.3f, {}},
                            .frozen = false,
                            .hidden = 4}};
        server.set_volume(volume);
        server.set_scene(scene);
        server.publish({make_band_network(spec, 190, 250, 4, 1, 1),
                        make_band_network(spec, 70, 135, 4, 2, 1)});
    }
    protocol::ClientOptions client_options() const {
        protocol::ClientOptions o;
        o.server = {"127.0.0.1", server.port()};
        return o;
    }
    // Frames until `done` holds (at most ~10 s of polling).
    void frames_until(WeightSource& source, const std::function<bool()>& done) {
        FrameLoopOptions one;
        one.frames = 1;
        for (int i = 0; i < 1000 && !done(); ++i) {
            run_frame_loop(context, renderer, source, one, log);
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
    }
};

TEST(RenderTrainer, SceneVolumeAndWeightsArriveOverTheWire) {
    TrainerFixture f;
    TrainerWeightSource source(f.client_options(), nullptr);  // no local volume: fetch it
    f.frames_until(source, [&] { return f.renderer.weight_version().has_value(); });
    ASSERT_TRUE(f.renderer.has_scene()) << source.state();
    EXPECT_EQ(f.renderer.weight_version(), 1u);
    EXPECT_NE(f.renderer.fragment_source().find("uBaked0"), std::string::npos);  // skull frozen
    EXPECT_NE(source.state().find("127.0.0.1"), std::string::npos);
    const auto first = f.renderer.read_rgb();
    const RenderCounters before = f.renderer.counters();

    f.server.publish({make_band_network(f.spec, 190, 250, 4, 1, 1),
                      make_band_network(f.spec, 60, 100, 4, 2, 2)});
    f.frames_until(source, [&] { return f.renderer.weight_version() == 2u; });
    EXPECT_EQ(f.renderer.weight_version(), 2u);
    const RenderCounters after = f.renderer.counters();
    EXPECT_EQ(after.weight_uploads, before.weight_uploads + 1);
    EXPECT_EQ(after.program_builds, before.program_builds);
    EXPECT_EQ(after.texture_uploads, before.texture_uploads);
    EXPECT_NE(f.renderer.read_rgb(), first);
}

TEST(RenderTrainer, LocalVolumeWithTheScenesHashIsUsed) {
    TrainerFixture f;
    TrainerWeightSource source(f.client_options(), f.volume);
    f.frames_until(source, [&] { return f.renderer.weight_version().has_value(); });
    ASSERT_TRUE(f.renderer.has_scene()) << source.state();
    EXPECT_EQ(f.server.stats().volume_bytes_sent, 0u);
}

// The window shows what the next frame will block on: state() says "baking" once the scene and
// its volume are here, before poll_scene() bakes, and stops saying it when the scene is built.
TEST(RenderTrainer, BakingIsAnnouncedBeforeTheSceneIsBuilt) {
    TrainerFixture f;
    TrainerWeightSource source(f.client_options(), f.volume);
    // SCENE comes before WEIGHTS: a frozen material is baked only once its weights are here, so
    // wait for both (under load the scene can be built a moment before the weights arrive).
    bool weights = false;
    for (int i = 0; i < 1000 && (!weights || source.state().find("baking") == std::string::npos);
         ++i) {
        weights |= !source.poll().empty();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(weights);
    EXPECT_NE(source.state().find(", baking 1 material"), std::string::npos) << source.state();
    const auto scene = source.poll_scene();
    ASSERT_NE(scene, nullptr);
    EXPECT_EQ(scene->materials.front().kind, MaterialKind::Baked);
    EXPECT_EQ(source.state().find("baking"), std::string::npos) << source.state();
}

TEST(RenderTrainer, UnreachableTrainerRendersBackgroundAndSaysSo) {
    OsMesaContext context(16, 16);
    VolumeRenderer renderer(context);
    protocol::ClientOptions o;
    o.server = {"127.0.0.1", 1};  // nothing listens there
    o.connect_timeout = std::chrono::milliseconds(200);
    TrainerWeightSource source(o, nullptr);
    std::ostringstream log;
    FrameLoopOptions two;
    two.frames = 2;
    EXPECT_NO_THROW(run_frame_loop(context, renderer, source, two, log));
    EXPECT_FALSE(renderer.has_scene());
    EXPECT_NE(source.state().find("127.0.0.1:1"), std::string::npos);
}

}  // namespace
}  // namespace volpaint
