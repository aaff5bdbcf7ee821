#include <chrono>
#include <cmath>

#include <gtest/gtest.h>

#include "common/classify/classify.h"
#include "common/classify/slice_geometry.h"
#include "common/volume/phantom.h"
#include "common/volume/segmentation_score.h"
#include "tests/scratch_dir.h"
#include "trainer/engine/engine.h"
#include "trainer/engine/slice_image.h"

namespace volpaint {
namespace {

using namespace std::chrono_literals;

// Strokes a user might paint on the 32^3 head phantom's middle slices: brain inside, shell,
// skull and background outside.
std::vector<Stroke> phantom_strokes() {
    std::vector<Stroke> s;
    for (int axis = 0; axis < 3; ++axis) {
        std::array<std::int64_t, 3> c{16, 16, 16};
        s.push_back({axis, c, 4, Paint::Material});
        for (std::int64_t offset : {-12, 12}) {
            auto o = c;
            o[(axis + 1) % 3] += offset;
            s.push_back({axis, o, 2, Paint::Background});
        }
        auto corner = c;
        corner[(axis + 1) % 3] = 1;
        corner[(axis + 2) % 3] = 1;
        s.push_back({axis, corner, 2, Paint::Background});
    }
    return s;
}

std::shared_ptr<const Volume> phantom_volume() {
    return std::make_shared<const Volume>(make_head_phantom(32, 3).volume);
}

TEST(Engine, PaintTrainsAndPublishesRisingVersions) {
    Engine engine(phantom_volume(), FeatureSpec::paper_scalar(), TrainingOptions{.hidden = 8});
    for (const Stroke& s : phantom_strokes()) engine.paint(s);
    EXPECT_GT(engine.live().paint.count(Paint::Material), 100);
    engine.start_training();
    ASSERT_TRUE(engine.wait_for_new_weights(0, 5s));
    const std::uint64_t first = engine.version();
    ASSERT_TRUE(engine.wait_for_new_weights(first, 5s));
    EXPECT_GT(engine.version(), first);
    const auto weights = engine.weights();
    ASSERT_EQ(weights.size(), 1u);
    EXPECT_EQ(weights[0].version, engine.version());
    EXPECT_EQ(weights[0].inputs, 11);
}

TEST(Engine, UndoRedoRestoreThePaint) {
    Engine engine(phantom_volume(), FeatureSpec::paper_scalar(), TrainingOptions{});
    engine.paint({2, {16, 16, 16}, 3, Paint::Material});
    const auto painted = engine.live().paint.count(Paint::Material);
    engine.paint({2, {16, 16, 16}, 2, Paint::None});  // erase the middle
    EXPECT_LT(engine.live().paint.count(Paint::Material), painted);
    EXPECT_EQ(engine.live().paint.at(16, 16, 16), Paint::None);
    EXPECT_TRUE(engine.undo());
    EXPECT_EQ(engine.live().paint.count(Paint::Material), painted);
    EXPECT_TRUE(engine.redo());
    EXPECT_EQ(engine.live().paint.at(16, 16, 16), Paint::None);
    EXPECT_TRUE(engine.undo());
    EXPECT_TRUE(engine.undo());
    EXPECT_FALSE(engine.undo());
    EXPECT_EQ(engine.live().paint.count(Paint::Material), 0);
}

// The samples the loop trains on follow painting, erasing, undo and redo, and
// are those a full extraction of the paint would give.
TEST(Engine, SamplesFollowPaintEraseUndoAndRedo) {
    auto volume = phantom_volume();
    Engine engine(volume, FeatureSpec::paper_scalar(), TrainingOptions{});
    const auto full = [&] { return extract_samples(*volume, engine.spec(), engine.live().paint); };
    const auto expect_full = [&](const char* when) {
        const SampleSet a = engine.painted_samples(), b = full();
        EXPECT_EQ(a.features, b.features) << when;
        EXPECT_EQ(a.labels, b.labels) << when;
        EXPECT_EQ(a.groups, b.groups) << when;
        engine.pause_training();  // returns once the loop holds the samples
        // The loop trains on the paint and, after it, the background prior's samples.
        EXPECT_EQ(engine.status().samples, engine.live_samples().size()) << when;
        EXPECT_GE(engine.live_samples().size(), b.size()) << when;
    };
    for (const Stroke& s : phantom_strokes()) engine.paint(s);
    expect_full("painted");
    const std::size_t painted = engine.painted_samples().size();
    engine.paint({2, {16, 16, 16}, 3, Paint::None});
    expect_full("erased");
    EXPECT_LT(engine.painted_samples().size(), painted);
    engine.paint({2, {16, 16, 16}, 2, Paint::Background});
    expect_full("repainted");
    ASSERT_TRUE(engine.undo());
    ASSERT_TRUE(engine.undo());
    expect_full("undone");
    EXPECT_EQ(engine.painted_samples().size(), painted);
    ASSERT_TRUE(engine.redo());
    expect_full("redone");
}

// A stroke costs its voxels, not the volume: 2 000 small strokes on 256^3 take milliseconds,
// where rescanning the 16.8 M voxels for each would take minutes in all.
// Speed is the trainer bench's (paint_10000_strokes_colin27_s); this checks that the incremental
// samples of thousands of overlapping strokes still hold one row per painted voxel.
TEST(Engine, ThousandsOfStrokesKeepOneSamplePerPaintedVoxel) {
    auto volume = std::make_shared<const Volume>(Volume({256, 256, 256}, 1));
    Engine engine(volume, FeatureSpec::paper_scalar(), TrainingOptions{});
    for (int i = 0; i < 2000; ++i) {
        const std::int64_t x = 8 + (i * 37) % 240, y = 8 + (i * 91) % 240, z = 8 + (i * 13) % 240;
        engine.paint({i % 3, {x, y, z}, 3, i % 2 ? Paint::Material : Paint::Background});
    }
    engine.pause_training();  // returns once the loop holds the samples
    const PaintLayer& paint = engine.live().paint;
    const auto painted = std::size_t(paint.count(Paint::Material) + paint.count(Paint::Background));
    EXPECT_GT(painted, 5000u);
    EXPECT_EQ(engine.status().samples, painted);
}

TEST(Engine, ADragIsOneActionForUndo) {
    Engine engine(phantom_volume(), FeatureSpec::paper_scalar(), TrainingOptions{});
    engine.paint({2, {5, 5, 16}, 2, Paint::Background});
    const std::vector<Stroke> first = {{2, {14, 16, 16}, 2, Paint::Material},
                                       {2, {15, 16, 16}, 2, Paint::Material}};
    const std::vector<Stroke> more = {{2, {16, 16, 16}, 2, Paint::Material},
                                      {2, {18, 16, 16}, 2, Paint::Material}};
    engine.paint(first, false);
    engine.paint(more, true);  // the same drag, a frame later
    EXPECT_EQ(engine.live().strokes().size(), 5u);
    EXPECT_EQ(engine.live().paint.stroke_at(18, 16, 16), 1);  // sample group = the action
    ASSERT_TRUE(engine.undo());
    EXPECT_EQ(engine.live().strokes().size(), 1u);
    EXPECT_EQ(engine.live().paint.count(Paint::Material), 0);
    EXPECT_GT(engine.live().paint.count(Paint::Background), 0);
    ASSERT_TRUE(engine.redo());
    EXPECT_EQ(engine.live().strokes().size(), 5u);
    EXPECT_EQ(engine.live().paint.at(18, 16, 16), Paint::Material);
}

// Through the session file, as a restart does: saved sessions used to lose their undo groups, so
// after a restart Ctrl+Z undid one dab of a drag instead of the drag.
TEST(Engine, ASavedDragIsStillOneActionAfterARestart) {
    auto volume = phantom_volume();
    Engine engine(volume, FeatureSpec::paper_scalar(), TrainingOptions{.average_steps = 17});
    engine.paint({2, {5, 5, 16}, 2, Paint::Background});
    const std::vector<Stroke> drag = {{2, {14, 16, 16}, 2, Paint::Material},
                                      {2, {15, 16, 16}, 2, Paint::Material},
                                      {2, {16, 16, 16}, 2, Paint::Material}};
    engine.paint(drag, false);
    const auto path = (testing::scratch_dir() / "restart.volpaint").string();
    save_session(path, engine.to_session("phantom", "hash"));
    const auto restored = Engine::restore(volume, load_session(path));
    EXPECT_EQ(restored->options().average_steps, 17);
    ASSERT_TRUE(restored->undo());
    EXPECT_EQ(restored->live().strokes().size(), 1u);
    EXPECT_EQ(restored->live().paint.count(Paint::Material), 0);
}

TEST(Engine, AddingAMaterialFreezesTheLiveOne) {
    Engine engine(phantom_volume(), FeatureSpec::paper_scalar(), TrainingOptions{.hidden = 4});
    for (const Stroke& s : phantom_strokes()) engine.paint(s);
    engine.start_training();
    ASSERT_TRUE(engine.wait_for_new_weights(0, 5s));
    engine.add_material({"shell", {0.9f, 0.8f, 0.6f}, 0.3f, {}});
    ASSERT_EQ(engine.materials().size(), 2u);
    EXPECT_TRUE(engine.materials()[0].frozen);
    const WeightSet frozen = *engine.materials()[0].weights;
    engine.paint({2, {16, 16, 16}, 3, Paint::Background});
    engine.paint({2, {16, 4, 16}, 2, Paint::Material});
    ASSERT_TRUE(engine.wait_for_new_weights(engine.version(), 5s));
    EXPECT_EQ(*engine.materials()[0].weights, frozen);  // only the newest trains
    const auto all = engine.weights();
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(all[1].material_id, 1u);
}

// The first material takes the palette's first colour; one added after it, the next colour not
// in use: with the first recoloured by the user to the second colour, the first, then the third.
TEST(Engine, MaterialsTakeDistinctPaletteColours) {
    Engine engine(phantom_volume(), FeatureSpec::paper_scalar(), TrainingOptions{.hidden = 4});
    const auto palette = material_palette();
    EXPECT_EQ(engine.live().style.colour, palette[0]);
    MaterialStyle style = engine.live().style;
    style.colour = palette[1];
    engine.set_style(0, style);
    engine.add_material({"shell", next_material_colour(engine.colours()), 0.3f, {}});
    EXPECT_EQ(engine.live().style.colour, palette[0]);
    engine.add_material({"skull", next_material_colour(engine.colours()), 0.3f, {}});
    EXPECT_EQ(engine.live().style.colour, palette[2]);
    EXPECT_EQ(engine.colours(), (std::vector<Rgb>{palette[1], palette[0], palette[2]}));
}

// Trains until the engine has taken at least `steps` more steps: an amount of training, not of
// time (a version is published every 50 ms, so on a loaded machine a version holds fewer steps).
bool train_steps(Engine& engine, std::int64_t steps) {
    const std::int64_t target = engine.status().steps + steps;
    engine.start_training();
    for (int i = 0; i < 2000 && engine.status().steps < target; ++i)
        if (!engine.wait_for_new_weights(engine.version() + 1, 5s)) break;
    engine.pause_training();
    engine.refresh_weights();
    return engine.status().steps >= target;
}

TEST(Engine, SessionRestoresTheSameClassification) {
    auto volume = phantom_volume();
    // Strong regularisation (noise 0.3 on every input, weight decay 1e-3) so that the network
    // settles within the 3 000 steps this test trains: then a resumed net that did not start from
    // the saved weights stands out. With the lighter defaults the boundary is still moving (12 to
    // 22 of 1 024 voxels flip in the short resumed run), which says nothing about the session.
    Engine engine(
        volume, FeatureSpec::paper_scalar(),
        TrainingOptions{
            .hidden = 8, .weight_decay = 1e-3f, .input_noise = 0.3f, .position_noise = 0.3f});
    for (const Stroke& s : phantom_strokes()) engine.paint(s);
    ASSERT_TRUE(train_steps(engine, 3000));
    const Session session = engine.to_session("phantom", "hash");
    const auto restored = Engine::restore(volume, session);
    std::vector<float> a(32 * 32), b(32 * 32);
    ASSERT_TRUE(engine.classify_slice(0, 2, 16, a));
    ASSERT_TRUE(restored->classify_slice(0, 2, 16, b));
    EXPECT_EQ(a, b);
    EXPECT_EQ(restored->live().paint.count(Paint::Material),
              engine.live().paint.count(Paint::Material));
    EXPECT_EQ(restored->version(), engine.version());

    // Training resumes from the saved weights: a little more training barely moves the slice.
    ASSERT_TRUE(train_steps(*restored, 1000));
    std::vector<float> c(32 * 32);
    ASSERT_TRUE(restored->classify_slice(0, 2, 16, c));
    int flipped = 0;
    for (std::size_t i = 0; i < a.size(); ++i) flipped += (a[i] >= 0.5f) != (c[i] >= 0.5f);
    EXPECT_LT(flipped, 20) << "voxels that changed class after resuming";
}

TEST(SliceImage, ColourBarRunsFromBlueToPinkAndLayoutFollowsTheAxis) {
    const auto blue = probability_colour(0), pink = probability_colour(1),
               nan = probability_colour(std::nanf(""));
    EXPECT_GT(blue[2], blue[0]);
    EXPECT_GT(pink[0], 200);
    EXPECT_EQ(nan, blue);
    EXPECT_EQ((slice_size({3, 4, 5}, 0)), (std::array<std::int64_t, 2>{4, 5}));
    EXPECT_EQ((slice_size({3, 4, 5}, 1)), (std::array<std::int64_t, 2>{3, 5}));
    const RgbImage bar = with_colour_bar(RgbImage(40, 30));
    EXPECT_GT(bar.width, 40);
    EXPECT_EQ(uncertainty_colour(0.5f)[0], 255);
    EXPECT_EQ(uncertainty_colour(0.0f)[0], 0);
    // The uncertainty view's own bar: its middle (p = 0.5) is the uncertainty view's brightest
    // colour, where the probability bar's middle is red-green.
    RgbImage key = with_colour_bar(RgbImage(40, 120), true);
    RgbImage plain = with_colour_bar(RgbImage(40, 120));
    const int bar_x = 40 + 6;  // inside the bar, past its 4-pixel gap
    const std::uint8_t* middle = key.pixel(bar_x, key.height / 2);
    EXPECT_NEAR(middle[0], uncertainty_colour(0.5f)[0], 8);
    EXPECT_NE(plain.pixel(bar_x, plain.height / 2)[0], middle[0]);
}

}  // namespace
}  // namespace volpaint

namespace volpaint {
namespace {

// A frozen material's paint stays visible, dimmed, beneath the live material's.
TEST(SliceImage, FrozenPaintIsTintedLessThanLivePaint) {
    Volume v(Dims{8, 8, 1}, 1);  // all 0: a black slice
    PaintLayer frozen(v.dims()), live(v.dims());
    frozen.apply(Stroke{.axis = 2, .center = {2, 2, 0}, .radius = 0, .paint = Paint::Material}, 0);
    live.apply(Stroke{.axis = 2, .center = {5, 5, 0}, .radius = 0, .paint = Paint::Material}, 0);
    RgbImage img = grey_slice(v, 2, 0, {0.0f, 1.0f});
    tint_with_paint(img, frozen, 2, 0, {1, 0, 0}, 0.25f);
    tint_with_paint(img, live, 2, 0, {1, 0, 0}, 0.6f);
    const int rows = img.height;
    const std::uint8_t frozen_red = img.pixel(2, rows - 1 - 2)[0];
    const std::uint8_t live_red = img.pixel(5, rows - 1 - 5)[0];
    EXPECT_GT(frozen_red, 0);          // visible
    EXPECT_LT(frozen_red, live_red);   // dimmer than the live paint
    EXPECT_EQ(img.pixel(0, 0)[0], 0);  // unpainted stays as it was
}

std::array<std::uint8_t, 3> bytes(const Rgb& c) {
    return {std::uint8_t(std::lround(255 * c[0])), std::uint8_t(std::lround(255 * c[1])),
            std::uint8_t(std::lround(255 * c[2]))};
}

std::array<std::uint8_t, 3> at(RgbImage& img, int u, int v) {
    const std::uint8_t* px = img.pixel(u, img.height - 1 - v);
    return {px[0], px[1], px[2]};
}

// Each material's paint in its own colour: material solid, "not material" the same colour
// hatched (on the stripes its colour, between them mostly the slice beneath).
TEST(SliceImage, PaintCarriesItsMaterialsColour) {
    Volume v(Dims{12, 12, 1}, 1);  // black
    const Rgb brain = material_palette()[0], thalamus = material_palette()[1];
    PaintLayer first(v.dims()), second(v.dims());
    first.apply(Stroke{.axis = 2, .center = {3, 3, 0}, .radius = 2, .paint = Paint::Material}, 0);
    second.apply(Stroke{.axis = 2, .center = {8, 8, 0}, .radius = 2, .paint = Paint::Material}, 0);
    second.apply(Stroke{.axis = 2, .center = {8, 3, 0}, .radius = 2, .paint = Paint::Background},
                 1);
    RgbImage img = grey_slice(v, 2, 0, {0.0f, 1.0f});
    tint_with_paint(img, first, 2, 0, brain, 1.0f);
    tint_with_paint(img, second, 2, 0, thalamus, 1.0f);
    EXPECT_EQ(at(img, 3, 3), bytes(brain));
    EXPECT_EQ(at(img, 4, 2), bytes(brain));
    EXPECT_EQ(at(img, 8, 8), bytes(thalamus));
    EXPECT_NE(bytes(brain), bytes(thalamus));
    // "Not material" around (8, 3): full colour on the stripes, a fifth of it between.
    int stripes = 0, gaps = 0;
    for (int u = 7; u <= 9; ++u)
        for (int v2 = 2; v2 <= 4; ++v2) {
            const auto px = at(img, u, v2);
            if (on_hatch_stripe(u, v2)) {
                EXPECT_EQ(px, bytes(thalamus)) << u << "," << v2;
                ++stripes;
            } else {
                EXPECT_NEAR(px[0], 0.2 * bytes(thalamus)[0], 1.0) << u << "," << v2;
                ++gaps;
            }
        }
    EXPECT_GT(stripes, 0);
    EXPECT_GT(gaps, 0);
    EXPECT_EQ(at(img, 0, 11), (std::array<std::uint8_t, 3>{0, 0, 0}));  // unpainted
}

}  // namespace
}  // namespace volpaint
