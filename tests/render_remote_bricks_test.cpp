// The renderer on a volume it never holds whole: a trainer-side protocol::Server serves a
// three-level BigDataViewer pyramid with set_source (no set_volume), a TrainerWeightSource over
// real sockets on 127.0.0.1 builds its first scene from the coarse level alone (bytes before it
// bounded), the first frame shows only that level, and frames refine brick by brick until, at
// rest, the image is the whole-volume path's within the reference tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "common/volume/bdv_writer.h"
#include "common/volume/in_memory_source.h"
#include "common/volume/open_source.h"
#include "common/volume/phantom.h"
#include "protocol/server.h"
#include "render_fixtures.h"
#include "renderer/band_network.h"
#include "renderer/osmesa_context.h"
#include "renderer/remote_volume.h"
#include "renderer/scene_builder.h"
#include "renderer/trainer_weight_source.h"
#include "renderer/volume_renderer.h"
#include "scratch_dir.h"

namespace volpaint {
namespace {

// The head phantom at 96^3, each voxel doubled along every axis, stored as uint16: 192^3, whose
// pyramid is 192, 96 and 48 voxels wide (3 x 3 x 3 bricks at level 0). Two corner cubes of 16^3
// hold the lowest and the highest value: the shading's value range is the coarse level's (the
// means of a noisy volume span less than its voxels), and with them it is level 0's too.
std::shared_ptr<const Volume> head_192() {
    const Volume head = make_head_phantom(96, 3).volume;
    auto v = std::make_shared<Volume>(Dims{192, 192, 192}, 1, Spacing{1, 1, 1}, DataType::UInt16);
    auto* out = reinterpret_cast<std::uint16_t*>(v->stored().data());
    for (std::int64_t z = 0; z < 192; ++z)
        for (std::int64_t y = 0; y < 192; ++y)
            for (std::int64_t x = 0; x < 192; ++x) {
                const float value = std::clamp(head.at(x / 2, y / 2, z / 2), 1.0f, 249.0f);
                const bool low = x < 16 && y < 16 && z < 16;
                const bool high = x >= 176 && y >= 176 && z >= 176;
                *out++ = std::uint16_t(low ? 0 : high ? 250 : std::lround(value));
            }
    return v;
}

// Level 2 (48^3, 216 KiB) and nothing finer fits: the first scene waits for it alone.
constexpr std::size_t kFirstFrameCap = 512 << 10;

protocol::ServerOptions quiet_local_server() {
    protocol::ServerOptions o;
    o.listen = {"127.0.0.1", 0};
    o.log = [](const std::string&) {};
    return o;
}

struct Streamed {
    static constexpr int kSize = 96;
    std::shared_ptr<const Volume> volume = head_192();
    FeatureSpec spec = FeatureSpec::paper_scalar();
    WeightSet weights = make_band_network(spec, 70, 135, 6, 1, 1);
    protocol::Scene scene;
    protocol::Server server{quiet_local_server()};
    OsMesaContext context{kSize, kSize};
    VolumeRenderer renderer{context};
    OrbitCamera camera{.azimuth_deg = 60, .elevation_deg = 25, .distance = 2.2f};

    Streamed() {
        const auto xml = (volpaint::testing::scratch_dir() / "head.xml").string();
        write_bdv(InMemorySource(volume), xml);
        std::shared_ptr<const VoxelSource> pyramid = open_source(xml);
        scene.version = 1;
        scene.volume = protocol::identify_volume(*volume);
        scene.spec = spec;
        scene.materials = {{.id = 1,
                            .style = {"head", {1.0f, 0.8f, 0.6f}, 0.3f, {}},
                            .frozen = false,
                            .hidden = weights.hidden}};
        server.set_source(pyramid, scene.volume.hash);  // and no set_volume: never whole
        server.set_scene(scene);
        server.publish({weights});
    }
    protocol::ClientOptions client_options() const {
        protocol::ClientOptions o;
        o.server = {"127.0.0.1", server.port()};
        return o;
    }
    bool skip_empty = true;
    std::vector<std::uint8_t> render(float step = 1.0f) {
        RenderSettings rs;
        rs.jitter = false;
        rs.step_voxels = step;
        rs.skip_empty = skip_empty;
        renderer.render(camera, rs);
        return renderer.read_rgb();
    }
    bool all_shown_at(int finest) const {
        int shown = 0;
        for (const int level : renderer.bricks()->residency().shown())
            if (level != kNoBrick) {
                if (level > finest) return false;
                ++shown;
            }
        return shown > 0;
    }
};

void expect_same_image(const std::vector<std::uint8_t>& whole,
                       const std::vector<std::uint8_t>& streamed) {
    ASSERT_EQ(whole.size(), streamed.size());
    int worst = 0;
    double mean = 0;
    for (std::size_t i = 0; i < whole.size(); ++i) {
        const int e = std::abs(int(whole[i]) - int(streamed[i]));
        worst = std::max(worst, e);
        mean += e;
    }
    mean /= double(whole.size());
    EXPECT_LE(worst, 3);  // tests/render_bricks_test.cpp's limits
    EXPECT_LE(mean, 0.1);
    EXPECT_GT(test::coverage(whole, 40), 0.05);
}

TEST(RenderRemoteBricks, TheCoarsestLevelThatFitsIsTheFirstScenesVolume) {
    SourceLayout layout;
    layout.type = DataType::UInt16;
    for (const std::int64_t n : {2048, 1024, 512, 256, 128, 64})
        layout.levels.push_back({Dims{n, n, n}, {1, 1, 1}, {64, 64, 64}});
    EXPECT_EQ(coarse_level(layout, kFirstFrameBytes), 3);  // 256^3 uint16: 32 MiB + 4.5 MiB
    EXPECT_EQ(coarse_level(layout, 1 << 20), 5);
    EXPECT_EQ(coarse_level(layout, 1000), std::nullopt);  // not even 64^3
    layout.levels.resize(1);
    EXPECT_EQ(coarse_level(layout, kFirstFrameBytes), std::nullopt);  // one level: fetch whole
}

// The live network on `path`: in the shader on the atlas's samples, or baked brick by brick
// (below the held level on a window of each brick, bake_bricks). `memory`: the renderer's memory
// limit, which bounds the bricks it holds (0: its default).
void first_frame_coarse_then_refined_to_the_whole_image(LivePath path, std::size_t memory = 0) {
    Streamed f;
    f.renderer.set_live_path(path);
    protocol::ClientOptions options = f.client_options();
    options.limits.max_volume_bytes = memory;
    TrainerWeightSource source(options, nullptr);
    source.set_brick_rule(BrickMode::Auto, 1 << 20, 2048, kFirstFrameCap);  // 1 MiB of textures
    std::shared_ptr<const RenderScene> scene;
    for (int i = 0; i < 1000 && !scene; ++i) {
        source.poll();
        scene = source.poll_scene();
        if (!scene) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_NE(scene, nullptr) << source.state();
    ASSERT_NE(source.remote(), nullptr);
    EXPECT_TRUE(source.streams(f.scene));
    EXPECT_EQ(scene->volume_level, 2);
    EXPECT_EQ(scene->volume->dims(), (Dims{48, 48, 48}));
    EXPECT_EQ(scene->grid_dims(), (Dims{192, 192, 192}));
    // Before the first frame: the coarse level's bricks, nothing finer.
    const std::uint64_t before_first = source.remote()->bytes_received();
    EXPECT_GT(before_first, 0u);
    EXPECT_LE(before_first, kFirstFrameCap);
    EXPECT_EQ(f.server.stats().volume_bytes_sent, 0u);

    f.renderer.set_scene(*scene);
    for (const WeightSet& w : source.poll()) f.renderer.update_weights(w);
    ASSERT_TRUE(f.renderer.weight_version().has_value());
    ASSERT_TRUE(f.renderer.bricked());
    // The scene as built for the first frame: every brick at the coarse level (the shader path
    // builds it once the weights are here, before any finer brick was asked for; the bake path
    // builds it twice, and the second build may find some already come).
    EXPECT_TRUE(f.all_shown_at(2)) << brick_summary(*f.renderer.bricks());
    if (path == LivePath::Shader)
        for (const int level : f.renderer.bricks()->residency().shown())
            if (level != kNoBrick) {
                EXPECT_EQ(level, 2);
            }
    const auto first = f.render();  // shows what has come by now, without waiting
    EXPECT_GT(test::coverage(first, 40), 0.05);

    // Frames never wait: each shows what has come, until every brick is at level 0.
    std::vector<std::uint8_t> refined;
    for (int i = 0; i < 2000 && !f.all_shown_at(0); ++i) {
        source.poll();
        refined = f.render();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(f.all_shown_at(0)) << brick_summary(*f.renderer.bricks());
    const OccupancyMask streamed_mask = f.renderer.occupancy();
    f.skip_empty = false;
    refined = f.render();
    f.skip_empty = true;

    f.renderer.set_brick_mode(BrickMode::Off);
    RenderScene whole = build_render_scene(f.scene, f.volume, std::vector<WeightSet>{f.weights});
    f.renderer.set_scene(whole);
    f.renderer.update_weights(f.weights);
    ASSERT_FALSE(f.renderer.bricked());
    f.render();
    // The bound from the coarse level never hides what level 0 shows: every occupancy brick
    // the whole volume marks is marked.
    for (std::size_t w = 0; w < streamed_mask.size(); ++w)
        EXPECT_EQ(f.renderer.occupancy()[w] & ~streamed_mask[w], 0u) << "word " << w;
    // Skipping by another mask moves the samples after each skip, so the images compare the
    // voxels with every sample marched on both sides.
    f.skip_empty = false;
    expect_same_image(f.render(), refined);
    EXPECT_NE(first, refined);  // the coarse level is not the volume
    if (memory > 0) {
        // Level 1's bricks went once level 0 showed; what stays is what the frames read (all of
        // level 0: every brick is occupied here) and the coarse level, never dropped.
        EXPECT_GT(source.remote()->bricks_evicted(), 0u);
        EXPECT_EQ(source.remote()->bricks_held_bytes(), (192u * 192 * 192 + 48 * 48 * 48) * 2);
    }
}

TEST(RenderRemoteBricks, FirstFrameFromTheCoarseLevelThenRefinedToTheWholeVolumesImage) {
    first_frame_coarse_then_refined_to_the_whole_image(LivePath::Shader);
}

// Within 1 MiB the renderer holds the coarse levels and the bricks its frames read, no more.
TEST(RenderRemoteBricks, BoundedByTheMemoryLimitTheRefinedImageIsTheSame) {
    first_frame_coarse_then_refined_to_the_whole_image(LivePath::Shader, 1 << 20);
}

TEST(RenderRemoteBricks, BakedBrickByBrickTheRefinedImageIsTheWholeVolumesToo) {
    first_frame_coarse_then_refined_to_the_whole_image(LivePath::Bake);
}

TEST(RenderRemoteBricks, OnlyAVolumeThatWouldNotFitStreams) {
    Streamed f;
    TrainerWeightSource source(f.client_options(), nullptr);
    source.set_brick_rule(BrickMode::Auto, std::size_t(768) << 20, 2048, kFirstFrameCap);
    for (int i = 0; i < 500 && !f.server.stats().handshakes; ++i) {
        source.poll();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    for (int i = 0; i < 200 && !source.client().source(); ++i) {
        source.poll();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_NE(source.client().scene(), std::nullopt);
    ASSERT_NE(source.client().source(), nullptr);
    EXPECT_FALSE(source.streams(*source.client().scene()));  // 56 MiB of taps fit 768 MiB
    source.set_brick_rule(BrickMode::Off, 1 << 20, 2048, kFirstFrameCap);
    EXPECT_FALSE(source.streams(*source.client().scene()));
    source.set_brick_rule(BrickMode::On, std::size_t(768) << 20, 2048, kFirstFrameCap);
    EXPECT_TRUE(source.streams(*source.client().scene()));
}

}  // namespace
}  // namespace volpaint
