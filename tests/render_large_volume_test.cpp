// Large volumes: baking slab by slab gives the texels and bounds a bake of
// the whole volume gives; a material baked from its network renders as one baked from its
// probabilities; a texture budget too small for the shader path makes auto bake without trying
// the shader, in 8-bit texels that render like 16-bit ones; with --bricks off a volume wider
// than GL's 3-D textures is refused by name (tests/render_bricks_test.cpp renders it in bricks).
#include <gtest/gtest.h>

#include <cstring>

#include "common/classify/classify.h"
#include "render_fixtures.h"
#include "render_view.h"
#include "renderer/live_path.h"
#include "renderer/volume_renderer.h"
#include "renderer/volume_textures.h"

namespace volpaint {
namespace {

struct Fixture : test::RenderView {
    std::shared_ptr<const Volume> volume = test::small_head(32);
    FeatureSpec spec = FeatureSpec::paper_scalar();
    WeightSet weights = test::random_weights(spec, 6, 11);
    RenderScene baked_scene(bool from_weights) const {
        RenderScene s = test::live_scene(volume, spec, weights.hidden, 0.3f);
        s.materials[0].kind = MaterialKind::Baked;
        if (from_weights)
            s.materials[0].weights = std::make_shared<const WeightSet>(weights);
        else
            s.materials[0].probability = test::probability_of(*volume, spec, weights);
        return s;
    }
};

// The texels a pack hands its sink, gathered into one volume-sized buffer.
template <class T>
std::vector<T> packed(BakedTexels& texels, const Volume& v, const ProbabilityPlanes& p,
                      TexelFormat format, std::int64_t slab_planes, CellMaxima& maxima,
                      int& slabs) {
    const std::size_t plane = std::size_t(v.dims().x * v.dims().y) * 4;
    std::vector<T> out(plane * std::size_t(v.dims().z), 0);
    slabs = 0;
    maxima = texels.pack(
        v, p, format,
        [&](std::int64_t z0, std::int64_t z1, const void* data) {
            std::memcpy(out.data() + std::size_t(z0) * plane, data,
                        std::size_t(z1 - z0) * plane * sizeof(T));
            ++slabs;
        },
        slab_planes);
    return out;
}

TEST(LargeVolume, ClassifyingPlanesGivesTheWholeVolumesValues) {
    Fixture f;
    const Dims d = f.volume->dims();
    std::vector<float> whole(std::size_t(d.count()));
    classify_volume(*f.volume, f.spec, f.weights, whole);
    const std::int64_t first = 5, last = 12, plane = d.x * d.y;
    std::vector<float> part(std::size_t((last - first) * plane));
    classify_planes(*f.volume, f.spec, f.weights, first, last, part);
    for (std::size_t i = 0; i < part.size(); ++i)
        ASSERT_EQ(part[i], whole[std::size_t(first * plane) + i]) << "voxel " << i;
    EXPECT_THROW(classify_planes(*f.volume, f.spec, f.weights, 20, d.z + 1, part),
                 std::invalid_argument);
}

TEST(LargeVolume, BakingSlabBySlabGivesTheTexelsOfOneWholeBake) {
    Fixture f;
    const Volume& v = *f.volume;
    const auto p = test::probability_of(v, f.spec, f.weights);
    const std::size_t plane = std::size_t(v.dims().x * v.dims().y);
    const ProbabilityPlanes planes = [&](std::int64_t z0, std::int64_t z1, std::span<float> out) {
        std::memcpy(out.data(), p->data() + std::size_t(z0) * plane,
                    std::size_t(z1 - z0) * plane * sizeof(float));
    };
    BakedTexels texels;
    CellMaxima whole_max, slab_max;
    int whole_slabs = 0, slabs = 0;
    const auto whole = packed<std::uint16_t>(texels, v, planes, TexelFormat::Rgba16, v.dims().z,
                                             whole_max, whole_slabs);
    // 3 planes a slab: every slab's halo (2 planes each side) crosses other slabs.
    const auto sliced =
        packed<std::uint16_t>(texels, v, planes, TexelFormat::Rgba16, 3, slab_max, slabs);
    EXPECT_EQ(whole_slabs, 1);
    EXPECT_EQ(slabs, (v.dims().z + 2) / 3);
    EXPECT_EQ(sliced, whole);
    EXPECT_EQ(slab_max.values(), whole_max.values());
    float most = 0;
    for (float m : whole_max.values()) most = std::max(most, m);
    EXPECT_GT(most, 0.5f);  // the bounds hold something: this network classifies some voxels
}

TEST(LargeVolume, EightBitTexelsAreTheSixteenBitOnesRounded) {
    Fixture f;
    const Volume& v = *f.volume;
    const ProbabilityPlanes planes = [&](std::int64_t z0, std::int64_t z1, std::span<float> out) {
        classify_planes(v, f.spec, f.weights, z0, z1, out);
    };
    BakedTexels texels;
    CellMaxima m16, m8;
    int slabs = 0;
    const auto t16 = packed<std::uint16_t>(texels, v, planes, TexelFormat::Rgba16, 7, m16, slabs);
    const auto t8 = packed<std::uint8_t>(texels, v, planes, TexelFormat::Rgba8, 7, m8, slabs);
    ASSERT_EQ(t16.size(), t8.size());
    for (std::size_t i = 0; i < t8.size(); ++i)
        ASSERT_NEAR(double(t8[i]) / 255.0, double(t16[i]) / 65535.0, 0.5 / 255.0 + 1e-6)
            << "texel channel " << i;
}

TEST(LargeVolume, BakedFromItsNetworkItRendersAsFromItsProbabilities) {
    Fixture f;
    f.renderer.set_scene(f.baked_scene(false));
    const auto from_probability = f.render();
    f.renderer.set_scene(f.baked_scene(true));
    const auto from_weights = f.render();
    EXPECT_GT(test::coverage(from_weights, 40), 0.1);
    EXPECT_EQ(from_weights, from_probability);
}

TEST(LargeVolume, AFrozenMaterialKeepsItsTextureAcrossScenes) {
    Fixture f;
    f.renderer.set_scene(f.baked_scene(true));
    const int uploads = f.renderer.counters().texture_uploads;
    f.renderer.set_scene(f.baked_scene(true));  // a new scene object, the same network
    EXPECT_EQ(f.renderer.counters().texture_uploads, uploads);
    RenderScene changed = f.baked_scene(true);
    WeightSet other = f.weights;
    other.w2[0] += 1.0f;  // same id and version, other weights: a trainer that restarted
    changed.materials[0].weights = std::make_shared<const WeightSet>(other);
    f.renderer.set_scene(changed);
    EXPECT_EQ(f.renderer.counters().texture_uploads, uploads + 1);
}

TEST(LargeVolume, OverTheTextureBudgetAutoBakesInEightBitsWithoutTryingTheShader) {
    Fixture f;
    f.renderer.set_scene(f.baked_scene(true));
    const auto sixteen = f.render();
    // The 32^3 phantom's taps take 2 x 256 KiB and a 16-bit bake 256 KiB: 0.2 MiB fits neither.
    f.renderer.set_texture_budget(0.2);
    f.renderer.set_live_path(LivePath::Auto);
    RenderScene live = test::live_scene(f.volume, f.spec, f.weights.hidden, 0.3f);
    f.renderer.set_scene(live);
    EXPECT_EQ(f.renderer.live_path(), LivePath::Bake);
    EXPECT_NE(f.renderer.live_path_decision().find("texture budget"), std::string::npos)
        << f.renderer.live_path_decision();
    f.renderer.update_weights(f.weights);
    const int uploads = f.renderer.counters().texture_uploads;
    const auto eight = f.render();
    EXPECT_EQ(f.renderer.counters().texture_uploads, uploads);  // no tap textures on demand
    EXPECT_NE(f.renderer.fragment_source().find("uBaked0"), std::string::npos);
    EXPECT_EQ(f.renderer.fragment_source().find("uTaps0"), std::string::npos);
    // 8-bit probabilities and normals: the same image within a few levels.
    double worst = 0, total = 0;
    for (std::size_t i = 0; i < eight.size(); ++i) {
        const double diff = std::abs(double(eight[i]) - double(sixteen[i]));
        worst = std::max(worst, diff);
        total += diff;
    }
    EXPECT_GT(test::coverage(eight, 40), 0.1);
    EXPECT_LE(total / double(eight.size()), 1.0) << "worst " << worst;
}

TEST(LargeVolume, WithoutBricksAVolumeWiderThanGlsThreeDTexturesIsRefusedByName) {
    Fixture f;
    f.renderer.set_brick_mode(BrickMode::Off);
    GLint most = 0;
    f.context.gl().GetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &most);
    auto wide = std::make_shared<Volume>(Dims{std::int64_t(most) + 1, 2, 2}, 1);
    RenderScene s = test::live_scene(wide, f.spec, 4, 0.3f);
    try {
        f.renderer.set_scene(s);
        FAIL() << "a volume wider than GL_MAX_3D_TEXTURE_SIZE was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(std::to_string(most)), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace volpaint
