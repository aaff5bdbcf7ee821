// Whole images: the GL ray caster against a CPU reference with the same sampling; frozen (baked)
// against live; empty-space skipping and cutting planes.
#include <cmath>

#include <gtest/gtest.h>

#include "renderer/interactive_step.h"

#include "render_fixtures.h"
#include "render_reference.h"
#include "renderer/band_network.h"
#include "renderer/osmesa_context.h"
#include "renderer/volume_renderer.h"

namespace volpaint {
namespace {

constexpr int kSize = 64;  // image side

struct ImageDiff {
    double mean = 0;           // mean absolute difference per channel, in 8-bit steps
    double fraction_over = 0;  // fraction of channels differing by more than the threshold
    int worst = 0;
};

ImageDiff compare(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
                  int threshold) {
    ImageDiff d;
    int over = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const int e = std::abs(int(a[i]) - int(b[i]));
        d.mean += e;
        d.worst = std::max(d.worst, e);
        over += e > threshold;
    }
    d.mean /= double(a.size());
    d.fraction_over = double(over) / double(a.size());
    return d;
}

using test::mean_brightness;

struct Fixture {
    std::shared_ptr<const Volume> volume = test::small_head(32);
    FeatureSpec spec = FeatureSpec::paper_scalar();
    WeightSet weights = make_band_network(spec, 70, 135, 6);
    OsMesaContext context{kSize, kSize};
    VolumeRenderer renderer{context};
    OrbitCamera camera{.azimuth_deg = 60, .elevation_deg = 25, .distance = 2.2f};

    std::vector<std::uint8_t> render(const RenderSettings& rs) {
        renderer.render(camera, rs);
        return renderer.read_rgb();
    }
};

void expect_matches_reference(Fixture& f, float step_voxels = 1.0f) {
    f.renderer.set_scene(test::live_scene(f.volume, f.spec, f.weights.hidden, 0.3f));
    f.renderer.update_weights(f.weights);
    RenderSettings rs;
    rs.step_voxels = step_voxels;
    rs.skip_empty = false;  // the reference marches every step
    rs.background = {0.1f, 0.1f, 0.2f};
    const auto gl = f.render(rs);
    const test::ReferenceRayCaster ref(*f.volume, f.spec, f.weights, {1.0f, 0.8f, 0.6f}, 0.3f);
    const auto cpu = ref.render(f.camera, rs, kSize, kSize);
    const ImageDiff d = compare(gl, cpu, 12);
    EXPECT_LE(d.worst, 3);
    EXPECT_LE(d.mean, 0.1);
    // The head covers the middle and the corners show the background.
    EXPECT_GT(mean_brightness(gl), 20.0);
    EXPECT_EQ(gl[0], std::uint8_t(std::lround(0.1f * 255)));
}

// Per pixel: the GL path reads unorm16 texels, the reference float voxels. Allowed: no channel
// off by more than 3 steps of 255, mean under 0.1 step (measured: worst 1, mean 0.0002).
TEST(RenderImage, HeadPhantomMatchesCpuReferenceRayCaster) {
    Fixture f;
    expect_matches_reference(f);
}

// The coarse steps of a moving camera and a finer step than one voxel: same samples, same
// opacity correction as the reference, so the same limits hold.
TEST(RenderImage, CoarseAndFineStepsMatchCpuReference) {
    for (const float step : {0.5f, 2.5f, kMaxInteractiveStep}) {
        SCOPED_TRACE(step);
        Fixture f;
        expect_matches_reference(f, step);
    }
}

// Opacity correction keeps a coarse-step frame close to the full-quality one: what a drag shows
// is the same head, a little noisier (measured: mean brightness 3.3 % lower at step 4).
TEST(RenderImage, CoarseStepKeepsTheBrightness) {
    Fixture f;
    f.renderer.set_scene(test::live_scene(f.volume, f.spec, f.weights.hidden, 0.3f));
    f.renderer.update_weights(f.weights);
    RenderSettings rs;
    const double full = mean_brightness(f.render(rs));
    rs.step_voxels = kMaxInteractiveStep;
    const double coarse = mean_brightness(f.render(rs));
    EXPECT_NEAR(coarse / full, 1.0, 0.05) << "full " << full << ", coarse " << coarse;
}

// Anisotropic voxels change the box, the step and the gradient; twelve neighbours use all four
// packed tap textures; squared positions are the trainer's recommended extra inputs.
TEST(RenderImage, AnisotropicTwelveNeighbourPhantomMatchesCpuReference) {
    Fixture f;
    auto v = std::make_shared<Volume>(make_head_phantom(24, 5).volume);
    v->set_spacing({0.8f, 1.0f, 1.7f});
    f.volume = v;
    f.spec.neighbours = 12;
    f.spec.position_squared = true;
    f.weights = make_band_network(f.spec, 70, 135, 5);
    expect_matches_reference(f);
}

// Skipping bricks whose interval bound is below kInvisibleAlpha changes almost nothing: samples
// after a jump sit at other positions along the ray (measured: mean 0.07 step, 0.1% of
// channels over 12 steps, worst 25 at a silhouette).
TEST(RenderImage, EmptySpaceSkippingKeepsTheImage) {
    Fixture f;
    f.renderer.set_scene(test::live_scene(f.volume, f.spec, f.weights.hidden, 0.3f));
    f.renderer.update_weights(f.weights);
    RenderSettings rs;
    rs.skip_empty = false;
    const auto full = f.render(rs);
    rs.skip_empty = true;
    const auto skipped = f.render(rs);
    const ImageDiff d = compare(full, skipped, 12);
    EXPECT_LE(d.mean, 0.5) << "worst " << d.worst;
    EXPECT_LE(d.fraction_over, 0.005) << "worst " << d.worst;
}

// A frozen material baked on the CPU renders like the same network live. Not pixel for pixel:
// baked classifies at voxel centres and interpolates probabilities, live classifies interpolated
// features, so silhouettes move by up to a voxel. Compared: coverage and brightness (unshaded).
TEST(RenderImage, BakedMaterialMatchesLiveNetworkUnshaded) {
    Fixture f;
    RenderScene live = test::live_scene(f.volume, f.spec, f.weights.hidden, 0.3f);
    live.shading = false;
    f.renderer.set_scene(live);
    f.renderer.update_weights(f.weights);
    const auto live_image = f.render({});
    RenderScene frozen = live;
    frozen.materials[0].kind = MaterialKind::Baked;
    frozen.materials[0].probability = test::probability_of(*f.volume, f.spec, f.weights);
    f.renderer.set_scene(frozen);
    const auto baked_image = f.render({});
    const auto coverage = [](const std::vector<std::uint8_t>& img) {
        return test::coverage(img, 64);
    };
    EXPECT_GT(coverage(live_image), 0.2);
    EXPECT_NEAR(coverage(baked_image), coverage(live_image), 0.1 * coverage(live_image));
    EXPECT_NEAR(mean_brightness(baked_image), mean_brightness(live_image),
                0.1 * mean_brightness(live_image));
}

// One plane cuts away a half-space; the remaining half still shows the head.
TEST(RenderImage, CuttingPlaneRemovesItsSide) {
    Fixture f;
    f.camera = {.azimuth_deg = 90, .elevation_deg = 0, .distance = 2.2f};  // looking along -y
    f.renderer.set_scene(test::live_scene(f.volume, f.spec, f.weights.hidden, 0.3f));
    f.renderer.update_weights(f.weights);
    RenderSettings rs;
    rs.cuts.push_back({{1, 0, 0}, 0.0f});  // cut away x > 0
    const auto img = f.render(rs);
    // From +y, world +x is on the image's left; measure both halves of the middle row.
    double left = 0, right = 0;
    const int y = kSize / 2;
    for (int x = 0; x < kSize; ++x)
        for (int c = 0; c < 3; ++c)
            (x < kSize / 2 ? left : right) += img[(std::size_t(y) * kSize + x) * 3 + c];
    EXPECT_LT(left, 0.1 * right);
    EXPECT_GT(right, 0.0);
    // A wedge (two planes) removes less than either half-space alone.
    rs.cuts.push_back({{0, 0, 1}, 0.0f});
    const auto wedge = f.render(rs);
    EXPECT_GT(mean_brightness(wedge), mean_brightness(img));
}

}  // namespace
}  // namespace volpaint
