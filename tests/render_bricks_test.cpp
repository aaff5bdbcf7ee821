// The bricked path (renderer/bricked_volume.h): the page table's residency and levels on the CPU,
// coarse levels by 2x2x2 means, and on OSMesa a 300^3 volume rendered through an atlas too
// small for all its bricks, live and baked, against the whole-texture path; a volume wider than
// the 3-D texture limit renders through bricks instead of being refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/volume/phantom.h"
#include "render_fixtures.h"
#include "render_view.h"
#include "renderer/band_network.h"
#include "renderer/brick_levels.h"
#include "renderer/brick_residency.h"
#include "renderer/brick_texels.h"
#include "renderer/osmesa_context.h"
#include "renderer/volume_renderer.h"
#include "common/volume/in_memory_source.h"

namespace volpaint {
namespace {

std::vector<int> all_at(const BrickResidency& r, int level) {
    return std::vector<int>(std::size_t(r.grid().brick_count()), level);
}

TEST(BrickResidency, WantedBricksGetSlotsAndThePageTableNamesThem) {
    BrickResidency r(Dims{130, 64, 64}, {2, 2, 1}, 2);  // 3 x 1 x 1 bricks, 4 slots
    std::vector<int> want = {0, kNoBrick, 0};
    const auto uploads = r.update(want);
    ASSERT_EQ(uploads.size(), 2u);
    EXPECT_EQ(r.page_table()[3], 1);      // brick 0: level 0 + 1
    EXPECT_EQ(r.page_table()[4 + 3], 0);  // brick 1: empty
    EXPECT_EQ(r.page_table()[8 + 3], 1);
    const auto at = r.slot_position(uploads[1].slot);
    EXPECT_EQ(r.page_table()[8], at[0]);
    EXPECT_EQ(r.page_table()[9], at[1]);
    EXPECT_TRUE(r.update(want).empty());  // resident already: nothing to upload
    EXPECT_EQ(r.evictions(), 0);
}

TEST(BrickResidency, TheLeastRecentlyUsedSlotIsEvictedFirst) {
    BrickResidency r(Dims{64 * 4, 64, 64}, {2, 1, 1}, 1);  // 4 bricks, 2 slots
    r.update({0, 0, kNoBrick, kNoBrick});
    r.update({0, kNoBrick, kNoBrick, kNoBrick});  // brick 1 not used this time
    const auto uploads = r.update({0, kNoBrick, 0, kNoBrick});
    ASSERT_EQ(uploads.size(), 1u);
    EXPECT_EQ(uploads[0].key.index[0], 2);
    EXPECT_EQ(r.evictions(), 1);
    EXPECT_EQ(r.shown()[1], kNoBrick);
    EXPECT_EQ(r.shown()[0], 0);  // kept: used more recently
}

TEST(BrickResidency, BricksThatDoNotFitAreShownCoarser) {
    BrickResidency r(Dims{256, 256, 64}, {2, 1, 1}, 3);  // 4 x 4 x 1 bricks, 2 slots
    r.update(all_at(r, 0));
    // Level 1 needs 2 x 2 bricks, level 2 one: the coarsest that fits is level 2.
    for (const int level : r.shown()) EXPECT_EQ(level, 2);
    EXPECT_EQ(r.page_table()[3], 3);
}

TEST(BrickLevels, CoarseLevelsAreMeansOfTheVoxelsTheyCover) {
    auto v = std::make_shared<Volume>(Dims{5, 4, 2}, 1);
    for (std::size_t i = 0; i < v->floats().size(); ++i) v->floats()[i] = float(i % 7);
    const InMemorySource source(v);
    EXPECT_EQ(level_dims(source.layout(), 1), (Dims{3, 2, 1}));
    const auto coarse = read_values(source, 1, VoxelBox{{0, 0, 0}, {3, 2, 1}});
    ASSERT_EQ(coarse.size(), 6u);
    double sum = 0;
    for (int z = 0; z < 2; ++z)
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 2; ++x) sum += v->at(x, y, z);
    EXPECT_FLOAT_EQ(coarse[0], float(sum / 8));
    // The last voxel along x covers one column only: its mean is of the 4 voxels there.
    sum = 0;
    for (int z = 0; z < 2; ++z)
        for (int y = 2; y < 4; ++y) sum += v->at(4, y, z);
    EXPECT_FLOAT_EQ(coarse[5], float(sum / 4));
    EXPECT_EQ(read_values(source, 0, VoxelBox{{1, 1, 1}, {2, 2, 2}}).front(), v->at(1, 1, 1));
}

// Per pixel, as tests/render_image_test.cpp's limits against the CPU reference: no channel off
// by more than 3 steps of 255, mean under 0.1 step.
void expect_same_image(const std::vector<std::uint8_t>& whole,
                       const std::vector<std::uint8_t>& bricked, double coverage = 0.05) {
    ASSERT_EQ(whole.size(), bricked.size());
    int worst = 0;
    double mean = 0;
    for (std::size_t i = 0; i < whole.size(); ++i) {
        const int e = std::abs(int(whole[i]) - int(bricked[i]));
        worst = std::max(worst, e);
        mean += e;
    }
    mean /= double(whole.size());
    EXPECT_LE(worst, 3);
    EXPECT_LE(mean, 0.1);
    EXPECT_GT(test::coverage(whole, 40), coverage);  // something shows
}

// Baked atlases are 16-bit where every brick's slot would fit the budget, else 8-bit (as
// whole baked textures): the small atlases here hold 8-bit baked texels.
std::size_t slot_bytes(int taps, int baked) {
    return BrickedVolume::slot_bytes(taps, baked, TexelFormat::Rgba8);
}

// The head phantom at 150^3, each voxel doubled along every axis: a 300^3 volume (5^3 bricks,
// the last ones partial) whose corners are empty background.
std::shared_ptr<const Volume> head_300() {
    const Volume head = make_head_phantom(150, 3).volume;
    auto v = std::make_shared<Volume>(Dims{300, 300, 300}, 1);
    for (std::int64_t z = 0; z < 300; ++z)
        for (std::int64_t y = 0; y < 300; ++y)
            for (std::int64_t x = 0; x < 300; ++x) v->at(x, y, z) = head.at(x / 2, y / 2, z / 2);
    return v;
}

struct Large {
    static constexpr int kSize = 96;
    std::shared_ptr<const Volume> volume;
    FeatureSpec spec = FeatureSpec::paper_scalar();
    WeightSet weights = make_band_network(spec, 70, 135, 6);
    OsMesaContext context{kSize, kSize};
    VolumeRenderer renderer{context};
    OrbitCamera camera{.azimuth_deg = 60, .elevation_deg = 25, .distance = 2.2f};

    explicit Large(std::shared_ptr<const Volume> v = head_300()) : volume(std::move(v)) {}

    std::vector<std::uint8_t> render(float step = 1.0f) {
        RenderSettings rs;
        rs.jitter = false;
        rs.step_voxels = step;
        renderer.render(camera, rs);
        return renderer.read_rgb();
    }
    RenderScene baked_scene() const {
        RenderScene s = test::live_scene(volume, spec, weights.hidden, 0.3f);
        s.materials[0].kind = MaterialKind::Baked;
        s.materials[0].weights = std::make_shared<const WeightSet>(weights);
        return s;
    }
    // The scene rendered whole, then through an atlas with about as many slots as bricks are
    // occupied, fewer than the volume has: at rest the same image; moving, coarse bricks evict
    // full-resolution ones, which come back at rest.
    void expect_partial_residency_renders_as_whole(const RenderScene& scene, bool live, int taps,
                                                   int baked) {
        renderer.set_brick_mode(BrickMode::Off);
        renderer.set_scene(scene);
        if (live) renderer.update_weights(weights);
        ASSERT_FALSE(renderer.bricked());
        const auto whole = render();
        renderer.set_brick_mode(BrickMode::On);
        if (live) renderer.update_weights(weights);
        ASSERT_TRUE(renderer.bricked());
        const std::int64_t bricks = renderer.bricks()->residency().grid().brick_count();
        const std::size_t occupied = renderer.bricks()->residency().resident().size();
        ASSERT_LT(occupied, std::size_t(bricks));
        // The smallest atlas that holds them: the empty bricks are never resident.
        std::size_t slots = occupied;
        while (true) {
            const auto s =
                atlas_slots(slots * slot_bytes(taps, baked), slot_bytes(taps, baked), 2048, bricks);
            if (std::size_t(s[0] * s[1] * s[2]) >= occupied) break;
            ++slots;
        }
        renderer.set_texture_budget(double(slots * slot_bytes(taps, baked)) / double(1 << 20));
        ASSERT_TRUE(renderer.bricked());
        ASSERT_LT(renderer.bricks()->residency().slot_count(), bricks);
        ASSERT_GE(std::size_t(renderer.bricks()->residency().slot_count()), occupied);
        const auto at_rest = render();
        expect_same_image(whole, at_rest);
        // Moving: coarser bricks take slots of full-resolution ones; at rest they come back.
        const int evictions = renderer.bricks()->residency().evictions();
        const auto moving = render(4.0f);
        EXPECT_GT(renderer.bricks()->residency().evictions(), evictions);
        for (const int level : renderer.bricks()->residency().shown())
            if (level != kNoBrick) {
                EXPECT_GE(level, 2);
            }
        EXPECT_GT(test::coverage(moving, 40), 0.05);
        expect_same_image(whole, render());
        for (const int level : renderer.bricks()->residency().shown())
            if (level != kNoBrick) {
                EXPECT_EQ(level, 0);
            }
    }
};

TEST(RenderBricks, LiveNetworkOnAPartlyResidentAtlasRendersAsWholeTextures) {
    Large f;
    f.expect_partial_residency_renders_as_whole(
        test::live_scene(f.volume, f.spec, f.weights.hidden), true, 2, 0);
}

TEST(RenderBricks, BakedMaterialOnAPartlyResidentAtlasRendersAsWholeTextures) {
    Large f;
    f.expect_partial_residency_renders_as_whole(f.baked_scene(), false, 0, 1);
}

TEST(RenderBricks, AVolumeWiderThanTheTextureLimitRendersThroughBricks) {
    auto wide = std::make_shared<Volume>(Dims{256, 40, 40}, 1);  // 4 bricks
    const Volume head = make_head_phantom(40, 3).volume;
    for (std::int64_t z = 0; z < 40; ++z)
        for (std::int64_t y = 0; y < 40; ++y)
            for (std::int64_t x = 0; x < 256; ++x) wide->at(x, y, z) = head.at(x % 40, y, z);
    Large f(wide);
    const RenderScene scene = test::live_scene(wide, f.spec, f.weights.hidden);
    f.renderer.set_scene(scene);
    f.renderer.update_weights(f.weights);
    ASSERT_FALSE(f.renderer.bricked());  // it fits: today's whole textures
    const auto whole = f.render();
    // 256 voxels wide: no whole texture holds it; an atlas of 2 x 2 x 1 slots of 66 does.
    f.renderer.set_texture_size_limit(200);
    EXPECT_TRUE(f.renderer.bricked());
    expect_same_image(whole, f.render(), 0.02);
    f.renderer.set_brick_mode(BrickMode::Off);
    try {
        f.renderer.set_scene(scene);
        FAIL() << "a volume wider than the texture limit was accepted with --bricks off";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("200"), std::string::npos) << e.what();
    }
}

TEST(RenderBricks, AVolumeWiderThanGlsThreeDTexturesRendersThroughBricks) {
    test::RenderView view;
    GLint most = 0;
    view.context.gl().GetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &most);
    auto wide = std::make_shared<Volume>(Dims{std::int64_t(most) + 1, 4, 4}, 1);
    for (std::size_t i = 0; i < wide->floats().size(); ++i) wide->floats()[i] = float(i % 200);
    const FeatureSpec spec = FeatureSpec::paper_scalar();
    view.renderer.set_scene(test::live_scene(wide, spec, 4, 0.3f));
    view.renderer.update_weights(make_band_network(spec, 70, 135, 4));
    EXPECT_TRUE(view.renderer.bricked());
    EXPECT_NO_THROW(view.render());
}

}  // namespace
}  // namespace volpaint
