// Probability -> opacity through each material's ramp: the GL path applies it as
// the CPU reference does; below the ramp nothing shows and no brick is marked, so haze and the
// bounding-box glow of low-probability voxels are gone; the paper's linear mapping still haze.
#include <gtest/gtest.h>

#include <cmath>

#include "common/classify/classify.h"
#include "common/features/features.h"
#include "common/features/normalisation.h"
#include "common/learning/network_trainer.h"
#include "render_fixtures.h"
#include "render_reference.h"
#include "renderer/occupancy.h"
#include "renderer/osmesa_context.h"
#include "renderer/volume_renderer.h"
#include "synthetic_samples.h"

namespace volpaint {
namespace {

constexpr int kSize = 64;
const glm::vec3 kBackground{0.1f, 0.1f, 0.2f};

// A network that says p everywhere: no weights, only the output bias.
WeightSet constant_network(const FeatureSpec& spec, float p) {
    WeightSet w;
    w.material_id = 1;
    w.version = 1;
    w.inputs = spec.input_count();
    w.hidden = 4;
    w.w1.assign(std::size_t(w.inputs) * w.hidden, 0.0f);
    w.b1.assign(w.hidden, 0.0f);
    w.w2.assign(w.hidden, 0.0f);
    w.b2 = std::log(p / (1.0f - p));
    return w;
}

struct Scene {
    std::shared_ptr<const Volume> volume = test::small_head(32);
    FeatureSpec spec = FeatureSpec::recommended_scalar();
    OsMesaContext context{kSize, kSize};
    VolumeRenderer renderer{context};
    OrbitCamera camera{.azimuth_deg = 60, .elevation_deg = 25, .distance = 2.2f};

    std::vector<std::uint8_t> render(const WeightSet& w, OpacityRamp ramp, float opacity = 0.3f,
                                     bool skip_empty = true) {
        RenderScene s = test::live_scene(volume, spec, w.hidden, opacity);
        s.materials[0].style.ramp = ramp;
        renderer.set_scene(s);
        renderer.update_weights(w);
        RenderSettings rs;
        rs.background = kBackground;
        rs.skip_empty = skip_empty;
        renderer.render(camera, rs);
        return renderer.read_rgb();
    }
};

bool is_background(const std::uint8_t* c) {
    return c[0] == std::lround(kBackground.x * 255) && c[1] == std::lround(kBackground.y * 255) &&
           c[2] == std::lround(kBackground.z * 255);
}

int background_pixels(const std::vector<std::uint8_t>& img) {
    int n = 0;
    for (std::size_t i = 0; i < img.size(); i += 3) n += is_background(&img[i]);
    return n;
}

// Pixels farther than two pixels from where the true mask shows (rendered as a baked material).
std::vector<bool> outside_silhouette(Scene& s, const LabelVolume& truth) {
    RenderScene scene;
    scene.volume = s.volume;
    scene.spec = s.spec;
    Material m;
    m.id = 1;
    m.kind = MaterialKind::Baked;
    m.style = {.name = "truth", .colour = {1, 1, 1}, .opacity = 1.0f, .ramp = {}};
    m.probability =
        std::make_shared<const std::vector<float>>(truth.data().begin(), truth.data().end());
    scene.materials.push_back(m);
    s.renderer.set_scene(scene);
    RenderSettings rs;
    rs.background = kBackground;
    s.renderer.render(s.camera, rs);
    const auto img = s.renderer.read_rgb();
    std::vector<bool> outside(std::size_t(kSize) * kSize, true);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            if (is_background(&img[(std::size_t(y) * kSize + x) * 3])) continue;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) {
                    const int u = std::clamp(x + dx, 0, kSize - 1),
                              v = std::clamp(y + dy, 0, kSize - 1);
                    outside[std::size_t(v) * kSize + u] = false;
                }
        }
    return outside;
}

TEST(RenderRamp, BelowTheRampNothingShowsAndNoBrickIsMarked) {
    Scene s;
    const WeightSet unsure = constant_network(s.spec, 0.3f);  // 0.3 < the default ramp's 0.4
    const auto crisp = s.render(unsure, OpacityRamp{});
    EXPECT_EQ(background_pixels(crisp), kSize * kSize);
    const auto paper = s.render(unsure, OpacityRamp::linear());
    EXPECT_LT(background_pixels(paper), kSize * kSize / 2);  // the haze the ramp removes

    OccupancyMask crisp_mask = empty_mask(), linear_mask = empty_mask();
    const BrickBounds bounds = brick_bounds(*s.volume);
    MaterialStyle style{.name = "m", .colour = {1, 1, 1}, .opacity = 0.3f, .ramp = {}};
    mark_live(bounds, s.spec, unsure, style, crisp_mask);
    style.ramp = OpacityRamp::linear();
    mark_live(bounds, s.spec, unsure, style, linear_mask);
    const auto bits = [](const OccupancyMask& m) {
        int n = 0;
        for (std::uint32_t w : m) n += std::popcount(w);
        return n;
    };
    EXPECT_EQ(bits(crisp_mask), 0);
    EXPECT_EQ(bits(linear_mask), bounds.grid.bricks());
}

// The ramp in GLSL is the ramp on the CPU: a non-default one, on a network whose probabilities
// span the ramp, matches the reference ray caster.
TEST(RenderRamp, TheShaderAppliesTheRampAsTheCpuReferenceDoes) {
    Scene s;
    s.spec = FeatureSpec::paper_scalar();
    const WeightSet w = test::random_weights(s.spec, 8, 11);
    const OpacityRamp ramp{0.3f, 0.45f};
    const auto gl = s.render(w, ramp, 0.3f, false);
    RenderSettings rs;
    rs.background = kBackground;
    rs.skip_empty = false;
    const test::ReferenceRayCaster ref(*s.volume, s.spec, w, {1.0f, 0.8f, 0.6f}, 0.3f, ramp);
    const auto cpu = ref.render(s.camera, rs, kSize, kSize);
    int worst = 0;
    double sum = 0;
    for (std::size_t i = 0; i < gl.size(); ++i) {
        const int e = std::abs(int(gl[i]) - int(cpu[i]));
        worst = std::max(worst, e);
        sum += e;
    }
    // unorm16 texels against float voxels, through a ramp 6.7x steeper than the identity
    EXPECT_LE(sum / double(gl.size()), 0.5);
    EXPECT_LE(worst, 24);
    EXPECT_LT(background_pixels(gl), kSize * kSize);  // something shows
    EXPECT_GT(background_pixels(gl), 0);              // and not everything
}

// Painted only well inside the box (8 voxels from every face), a network with position inputs
// extrapolates there: on this phantom about 16 % of the face voxels get p > 0.02 and 1.6 %
// p >= 0.4. With the paper's linear mapping the low ones glow over the faces around the brain;
// the default ramp removes that glow, and what is left outside the brain's true silhouette are
// the few spots the network itself calls brain (a classification error, not haze).
TEST(RenderRamp, TheRampRemovesTheGlowOfUnpaintedFaces) {
    const int n = 40, margin = 8;
    const Phantom p = make_head_phantom(n, 5);
    const FeatureSpec spec = FeatureSpec::recommended_scalar();  // position and position^2
    SampleSet samples(spec.input_count());
    std::vector<float> row(spec.input_count());
    for (int z = margin; z < n - margin; ++z)
        for (int y = margin; y < n - margin; ++y)
            for (int x = margin; x < n - margin; ++x) {
                if (x != n / 2 && y != n / 2 && z != n / 2) continue;  // three painted slices
                extract_features(p.volume, spec, x, y, z, row);
                samples.add(row, p.truth.at(x, y, z) != 0);
            }
    NetworkTrainer trainer(spec.input_count(), normalisation_from_volume(p.volume, spec), {});
    trainer.set_samples(std::move(samples));
    testing::train_steps(trainer, 3000);
    WeightSet w = trainer.export_weights();
    w.material_id = 1;  // test::live_scene's

    std::vector<float> prob(p.volume.dims().count());
    classify_volume(p.volume, spec, w, prob);
    Scene s;
    s.volume = std::make_shared<Volume>(p.volume);
    s.spec = spec;
    s.camera = {.azimuth_deg = 40, .elevation_deg = 25, .distance = 2.2f};
    const auto outside = outside_silhouette(s, p.truth);
    const auto shown_outside = [&](const std::vector<std::uint8_t>& img) {
        int shown = 0, all = 0;
        for (std::size_t i = 0; i < outside.size(); ++i) {
            if (!outside[i]) continue;
            all++;
            shown += !is_background(&img[i * 3]);
        }
        return double(shown) / double(all);
    };
    const double crisp = shown_outside(s.render(w, OpacityRamp{}, 0.6f));
    const double paper = shown_outside(s.render(w, OpacityRamp::linear(), 0.6f));
    RecordProperty("outside_shown_crisp", std::to_string(crisp));
    RecordProperty("outside_shown_linear", std::to_string(paper));
    std::printf("outside the brain's silhouette, shown: linear %.3f, default ramp %.3f\n", paper,
                crisp);
    EXPECT_GT(paper, 0.3);          // the paper's mapping: haze over the faces, around the brain
    EXPECT_LT(crisp, paper / 4.0);  // the default ramp: what is left is where p >= 0.4
}

}  // namespace
}  // namespace volpaint
