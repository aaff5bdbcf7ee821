// The renderer (its TrainerWeightSource and VolumeRenderer, and the volpaint-renderer and
// volpaint-probe binaries off-screen) against a trainer that lies (tests/lying_server.h): a clear
// error naming the trainer, no crash, the last good picture kept, bounded time.
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "binary_run.h"
#include "common/paint/paint_limits.h"
#include "lying_server.h"
#include "protocol_test_support.h"
#include "render_fixtures.h"
#include "renderer/band_network.h"
#include "renderer/frame_loop.h"
#include "renderer/osmesa_context.h"
#include "renderer/shader_generator.h"
#include "renderer/trainer_weight_source.h"
#include "scratch_dir.h"
#include "volume_values.h"

namespace volpaint {
namespace {

using namespace std::chrono_literals;
using protocol::testing::LyingServer;
using Clock = std::chrono::steady_clock;

using testing::BinaryRun;
using testing::run_binary;

BinaryRun run_renderer_measured(const std::string& args) {
    return testing::run_measured("volpaint-renderer", args);
}

std::string connect_args(const LyingServer& server) {
    return "--offscreen --width 32 --height 32 --connect 127.0.0.1:" +
           std::to_string(server.port());
}

// A small real volume and a scene for it: one live material (8 hidden units, the paper's spec).
struct LyingScene {
    std::shared_ptr<const Volume> volume = test::small_head(16);
    std::vector<float> wire = test::values_of(*volume);  // the float32 values a chunk carries
    FeatureSpec spec = FeatureSpec::paper_scalar();
    protocol::Scene scene;
    LyingScene() {
        scene = protocol::testing::make_scene(1, protocol::identify_volume(*volume));
        scene.spec = spec;
    }
    std::vector<std::uint8_t> good_weights() const {
        return protocol::encode(
            protocol::WeightsMessage{1, {make_band_network(spec, 70, 135, 8, 1, 1)}});
    }
    std::vector<std::uint8_t> seven_input_weights() const {
        return protocol::encode(
            protocol::WeightsMessage{2, {protocol::testing::make_weights(1, 2, 7, 8)}});
    }
    // Answers VOLUME_REQUEST with the whole volume in one chunk, then `then`.
    LyingServer::Replies volume_replies(LyingServer::Script then = {}) const {
        const auto* bytes = reinterpret_cast<const std::uint8_t*>(wire.data());
        const std::size_t n = wire.size() * sizeof(float);
        then.insert(then.begin(), protocol::encode(protocol::VolumeChunk{scene.volume.hash, 0, n,
                                                                         std::span(bytes, n)}));
        return {{protocol::MessageType::VolumeRequest, std::move(then)}};
    }
};

// In the frame loop: the bad weights are dropped, the last good ones keep rendering.
TEST(RenderLyingServer, WeightsForAnotherInputCountKeepTheLastGoodPicture) {
    LyingScene s;
    LyingServer server(LyingServer::after_welcome(
        {protocol::encode(s.scene), s.good_weights(), s.seven_input_weights()}));
    OsMesaContext context(32, 32);
    VolumeRenderer renderer(context);
    TrainerWeightSource source(protocol::testing::fast_client_options(server.port()), s.volume);
    std::ostringstream log;
    FrameLoopOptions one;
    one.frames = 1;
    const auto told = [&] { return log.str().find("WEIGHTS for 7 inputs") != std::string::npos; };
    for (int i = 0; i < 300 && !(told() && renderer.has_scene()); ++i) {
        ASSERT_NO_THROW(run_frame_loop(context, renderer, source, one, log));
        std::this_thread::sleep_for(10ms);
    }
    EXPECT_NE(log.str().find("127.0.0.1:" + std::to_string(server.port()) +
                             ": WEIGHTS for 7 inputs (material 1), the scene's spec has 11; "
                             "dropped the connection, keeping the last good weights"),
              std::string::npos)
        << log.str();
    ASSERT_TRUE(renderer.has_scene());
    EXPECT_EQ(renderer.weight_version(), 1u);
    EXPECT_NO_THROW(run_frame_loop(context, renderer, source, one, log));
}

// 1024 hidden units (legal on the wire) do not fit a fragment shader's uniforms: that
// material is baked instead of live, whether the scene or only its weights say 1024.
TEST(RenderLyingServer, NetworkTooBigForTheShaderIsBakedInstead) {
    for (const int scene_hidden : {1024, 8}) {
        LyingScene s;
        s.scene.materials[0].hidden = scene_hidden;
        LyingServer server(LyingServer::after_welcome(
            {protocol::encode(s.scene),
             protocol::encode(
                 protocol::WeightsMessage{1, {protocol::testing::make_weights(1, 1, 11, 1024)}})}));
        OsMesaContext context(32, 32);
        VolumeRenderer renderer(context);
        ASSERT_GT(renderer.fragment_uniform_vectors(), 0);
        EXPECT_LT(max_live_hidden(renderer.fragment_uniform_vectors(), 11), 1024);
        TrainerWeightSource source(protocol::testing::fast_client_options(server.port()), s.volume);
        source.set_uniform_vectors(renderer.fragment_uniform_vectors());
        std::ostringstream log;
        FrameLoopOptions one;
        one.frames = 1;
        const auto baked = [&] {
            return renderer.fragment_source().find("uBaked0") != std::string::npos;
        };
        for (int i = 0; i < 300 && !baked(); ++i) {
            ASSERT_NO_THROW(run_frame_loop(context, renderer, source, one, log)) << log.str();
            std::this_thread::sleep_for(10ms);
        }
        EXPECT_TRUE(baked()) << log.str();
        EXPECT_NE(log.str().find("1024 hidden units, this GPU's fragment shader holds"),
                  std::string::npos)
            << log.str();
        EXPECT_NE(log.str().find("baked on the CPU instead of live"), std::string::npos);
        EXPECT_NO_THROW(run_frame_loop(context, renderer, source, one, log));
    }
}

// The binary renders its frames after bad weights and says why it dropped them.
TEST(RenderLyingServer, RendererBinaryKeepsRenderingAfterBadWeights) {
    LyingScene s;
    // The lie comes once the renderer holds the volume (it asks for it only once).
    LyingServer server(LyingServer::after_welcome({protocol::encode(s.scene), s.good_weights()}),
                       s.volume_replies({s.seven_input_weights()}));
    const BinaryRun run = run_binary(
        "volpaint-renderer", connect_args(server) + " --wait 10 --frames 20 --frame-interval 20");
    EXPECT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(run.output.find("WEIGHTS for 7 inputs"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("keeping the last good weights"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("weights v1"), std::string::npos) << run.output;
}

// 40 frozen materials are refused on arrival: nothing is baked, the reason is printed.
TEST(RenderLyingServer, SceneWithTooManyFrozenMaterialsIsRefusedBeforeBaking) {
    LyingScene s;
    s.scene.materials.clear();
    // As many materials as a scene may hold, all frozen: one more to bake than a renderer can.
    for (std::uint32_t id = 1; id <= kMaxMaterials; ++id)
        s.scene.materials.push_back({id, {std::to_string(id), {1, 1, 1}, 0.3f, {}}, true, 8});
    std::vector<WeightSet> all;
    for (std::uint32_t id = 1; id <= kMaxMaterials; ++id)
        all.push_back(make_band_network(s.spec, 70, 135, 8, id, 1));
    LyingServer server(LyingServer::after_welcome(
        {protocol::encode(s.scene), protocol::encode(protocol::WeightsMessage{1, all})}));
    TrainerWeightSource source(protocol::testing::fast_client_options(server.port()), s.volume);
    const auto start = Clock::now();
    std::string event;
    while (event.empty() && Clock::now() - start < 3s) {
        source.poll();
        EXPECT_EQ(source.poll_scene(), nullptr);
        event = source.take_event();
    }
    EXPECT_NE(event.find("SCENE has 9 materials to bake, this renderer bakes at most 8"),
              std::string::npos)
        << event;
    EXPECT_LT(Clock::now() - start, 1s);

    const BinaryRun run = run_renderer_measured(connect_args(server) + " --wait 2");
    EXPECT_EQ(run.exit_code, 1) << run.output;
    EXPECT_NE(run.output.find("at most 8"), std::string::npos) << run.output;
    EXPECT_LT(run.seconds, 10);
    if (run.max_rss_kb >= 0) {
        EXPECT_LT(run.max_rss_kb, 256 * 1024) << run.output;
    }
}

// What a lying trainer sends for a scene naming a volume of `dims` whose bytes never come.
LyingServer::Script scene_of_volume(Dims dims) {
    protocol::VolumeIdentity volume;
    volume.dims = dims;
    volume.hash = 0x1234;
    return LyingServer::after_welcome({protocol::encode(protocol::testing::make_scene(1, volume))});
}

// A scene naming a huge volume, no --volume: refused at once, before any allocation.
TEST(RenderLyingServer, HugeVolumeIsRefusedAtOnceWithTheReason) {
    LyingServer server(scene_of_volume({65536, 65536, 65536}));
    const BinaryRun run = run_binary("volpaint-renderer", connect_args(server) + " --wait 10");
    EXPECT_EQ(run.exit_code, 1) << run.output;
    EXPECT_NE(run.output.find("more than the limit of"), std::string::npos) << run.output;
    EXPECT_LT(run.seconds, 8) << run.output;  // the refusal ends the wait
}

// 1024^3 within the memory limit: nothing is allocated before bytes arrive, so --wait
// is kept and the state says how far the volume got.
TEST(RenderLyingServer, LargeVolumeCostsNothingBeforeItsBytesCome) {
    LyingServer server(scene_of_volume({1024, 1024, 1024}));
    const BinaryRun run = run_renderer_measured(connect_args(server) + " --wait 2");
    EXPECT_EQ(run.exit_code, 1) << run.output;
    EXPECT_NE(run.output.find("no scene from the trainer after 2 s"), std::string::npos)
        << run.output;
    EXPECT_NE(run.output.find("volume 0%"), std::string::npos) << run.output;
    EXPECT_LT(run.seconds, 6) << run.output;
    if (run.max_rss_kb >= 0) {  // < 1 GiB
        EXPECT_LT(run.max_rss_kb, 1024 * 1024) << run.output;
    }
}

// Bytes that do not hash to the scene's hash: the renderer says so and stops waiting.
TEST(RenderLyingServer, VolumeHashMismatchIsShown) {
    LyingScene s;
    s.scene.volume.hash ^= 0x10;  // the true bytes come under a hash they do not have
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(s.wire.data());
    const std::size_t n = s.wire.size() * sizeof(float);
    LyingServer server(LyingServer::after_welcome({protocol::encode(s.scene), s.good_weights()}),
                       {{protocol::MessageType::VolumeRequest,
                         {protocol::encode(protocol::VolumeChunk{s.scene.volume.hash, 0, n,
                                                                 std::span(bytes, n)})}}});
    const BinaryRun run = run_binary("volpaint-renderer", connect_args(server) + " --wait 10");
    EXPECT_EQ(run.exit_code, 1) << run.output;
    EXPECT_NE(run.output.find("hash mismatch"), std::string::npos) << run.output;
    EXPECT_LT(run.seconds, 8) << run.output;
}

// 16 MiB of "[" as the SCENE: refused by size, quickly, with the reason.
TEST(RenderLyingServer, HostileSceneIsCheapAndNamed) {
    const std::string brackets(16u << 20, '[');
    LyingServer server(LyingServer::after_welcome({protocol::encode_frame(
        protocol::MessageType::Scene,
        std::span(reinterpret_cast<const std::uint8_t*>(brackets.data()), brackets.size()))}));
    const BinaryRun run = run_renderer_measured(connect_args(server) + " --wait 2");
    EXPECT_EQ(run.exit_code, 1) << run.output;
    EXPECT_NE(run.output.find("exceeds the maximum"), std::string::npos) << run.output;
    EXPECT_LT(run.seconds, 6) << run.output;
    if (run.max_rss_kb >= 0) {  // < 256 MiB
        EXPECT_LT(run.max_rss_kb, 256 * 1024) << run.output;
    }
}

// The probe prints an 8 MiB ERROR reason as one short, escaped line, once.
TEST(RenderLyingServer, ProbePrintsAHostileReasonEscapedAndCut) {
    const std::string reason = "\x1b[2J" + std::string(8u << 20, 'A');
    LyingServer server(LyingServer::after_welcome(
        {protocol::encode(protocol::ErrorMessage{"bad_payload", reason, true})}));
    const BinaryRun run =
        run_binary("volpaint-probe", "127.0.0.1:" + std::to_string(server.port()) + " --timeout 2");
    EXPECT_EQ(run.exit_code, 1) << run.output.substr(0, 400);
    EXPECT_LT(run.output.size(), 4096u) << run.output.substr(0, 400);
    EXPECT_EQ(run.output.find('\x1b'), std::string::npos);
    EXPECT_NE(run.output.find("\\x1b[2J"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("(8388612 bytes)"), std::string::npos) << run.output;
    // The client reconnects after each refusal; the probe says the reason once however often.
    std::size_t said = 0;
    for (auto at = run.output.find("\\x1b[2J"); at != std::string::npos;
         at = run.output.find("\\x1b[2J", at + 1))
        ++said;
    EXPECT_EQ(said, 1u) << run.output.substr(0, 400);
}

}  // namespace
}  // namespace volpaint
