#include "common/paint/strokes.h"

#include <filesystem>
#include <fstream>
#include <utility>

#include <gtest/gtest.h>

#include "common/paint/paint_layer.h"
#include "synthetic_samples.h"

namespace volpaint {

namespace {
std::string scratch_file(const std::string& name, const std::string& text) {
    std::filesystem::create_directories(VOLPAINT_SCRATCH_DIR);
    const std::string path = std::string(VOLPAINT_SCRATCH_DIR) + "/" + name;
    std::ofstream(path) << text;
    return path;
}

TEST(Strokes, ReadsTheBundledColin27Scripts) {
    for (const char* name : {"colin27_brain.json", "colin27_scalp.json"}) {
        const auto f = read_strokes(std::string(VOLPAINT_SOURCE_DIR) + "/scripts/strokes/" + name);
        EXPECT_GT(f.strokes.size(), 50u) << name;
        int material = 0;
        for (const auto& s : f.strokes) material += s.paint == Paint::Material;
        EXPECT_GT(material, 10) << name;
        EXPECT_LT(material, static_cast<int>(f.strokes.size())) << name;
    }
}

std::string error_of(const std::string& text) {
    const std::string path = scratch_file("bad_strokes.json", text);
    try {
        read_strokes(path);
    } catch (const StrokeError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("bad_strokes.json"), std::string::npos) << what;
        return what;
    }
    ADD_FAILURE() << "accepted: " << text;
    return "";
}

const std::string kHead = R"({"format": "volpaint-strokes/1", "strokes": [)";

// A malformed file and a fragment its error must contain.
struct Malformed {
    std::string text, error;
};

// One stroke with fields as JSON text; a null field is left out.
struct BadStroke {
    const char *axis, *center, *radius, *paint, *error;
    std::string json() const {
        std::string fields;
        for (const auto& [name, value] :
             {std::pair{"axis", axis}, {"center", center}, {"radius", radius}, {"paint", paint}})
            if (value)
                fields += std::string(fields.empty() ? "" : ", ") + '"' + name + "\": " + value;
        return "{" + fields + "}";
    }
};
}  // namespace

TEST(Strokes, ReadsTheBenchFiles) {
    // The benchmark strokes live beside the repository (../shared), as on CI; a plain clone
    // without them skips this check, and the bundled scripts below are read instead.
    const std::string path =
        std::string(VOLPAINT_SOURCE_DIR) + "/../shared/bench/brain_K20_seed0.json";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is not beside this clone";
    const auto f = read_strokes(path);
    EXPECT_EQ(f.volume, "ch2.nii.gz");
    EXPECT_EQ(f.task, "brain");
    EXPECT_EQ(f.ground_truth, "ch2bet.nii.gz > 0");
    ASSERT_EQ(f.strokes.size(), 120u);
    EXPECT_EQ(f.strokes[0], (Stroke{2, {137, 136, 72}, 4.0, Paint::Material}));
    int background = 0;
    for (const auto& s : f.strokes) background += s.paint == Paint::Background;
    EXPECT_EQ(background, 60);
}

TEST(Strokes, MalformedFilesNameTheFileAndTheReason) {
    const Malformed files[] = {
        {"{not json", "not valid JSON"},
        {"[1, 2]", "JSON object"},
        {R"({"strokes": []})", "missing 'format'"},
        {R"({"format": "volpaint-strokes/2", "strokes": []})", "unsupported"},
        {R"({"format": "volpaint-strokes/1"})", "'strokes'"},
    };
    for (const Malformed& m : files) EXPECT_NE(error_of(m.text).find(m.error), std::string::npos);
    const BadStroke strokes[] = {
        {"3", "[1,2,3]", "1", R"("material")", "stroke 0: 'axis' must be 0, 1 or 2"},
        {"0", "[1,2]", "1", R"("material")", "'center'"},
        {"0", "[1,2.5,3]", "1", R"("material")", "integer"},
        {"0", "[1,2,3]", "-1", R"("material")", "'radius'"},
        {"0", "[1,2,3]", "1", R"("bone")", "'paint'"},
        {"0", "[1,2,3]", nullptr, R"("bone")", "missing 'radius'"},
    };
    for (const BadStroke& b : strokes)
        EXPECT_NE(error_of(kHead + b.json() + "]}").find(b.error), std::string::npos) << b.json();
}

TEST(Strokes, MissingFileIsNamed) {
    try {
        read_strokes("no/such/strokes.json");
        FAIL();
    } catch (const StrokeError& e) {
        EXPECT_NE(std::string(e.what()).find("no/such/strokes.json"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
    }
}

TEST(PaintLayer, DisksInTheSlicePlaneLaterStrokesWin) {
    PaintLayer paint({10, 10, 10});
    // Radius 1 on axis 2: the centre and its 4 in-plane face neighbours.
    EXPECT_EQ(paint.apply({2, {5, 5, 5}, 1.0, Paint::Material}, 0), 5);
    EXPECT_EQ(paint.at(5, 5, 5), Paint::Material);
    EXPECT_EQ(paint.at(6, 5, 5), Paint::Material);
    EXPECT_EQ(paint.at(6, 6, 5), Paint::None);  // distance^2 = 2 > 1
    EXPECT_EQ(paint.at(5, 5, 6), Paint::None);  // another slice
    // Axis 0 paints in the y-z plane, clipped at the border.
    EXPECT_EQ(paint.apply({0, {5, 0, 5}, 1.0, Paint::Background}, 1), 4);
    EXPECT_EQ(paint.at(5, 0, 5), Paint::Background);
    EXPECT_EQ(paint.stroke_at(5, 0, 5), 1);
    EXPECT_EQ(paint.at(5, 5, 5), Paint::Material);
    EXPECT_EQ(paint.apply({2, {5, 5, 5}, 0.0, Paint::Background}, 2), 1);
    EXPECT_EQ(paint.at(5, 5, 5), Paint::Background);
    EXPECT_EQ(paint.count(Paint::Material), 4);
    EXPECT_EQ(paint.apply({2, {5, 5, 99}, 3.0, Paint::Material}, 3), 0);
    paint.apply({2, {5, 5, 5}, 1.0, Paint::None}, 4);
    EXPECT_EQ(paint.count(Paint::Material), 0);
}

TEST(PaintLayer, SamplesCarryFeaturesLabelsAndStrokes) {
    const auto v =
        testing::make_volume(8, [](int x, int y, int z) { return float(x + 10 * y + 100 * z); });
    PaintLayer paint(v.dims());
    paint.apply({2, {2, 2, 3}, 0.0, Paint::Material}, 7);
    paint.apply({1, {6, 4, 1}, 0.0, Paint::Background}, 8);
    const FeatureSpec spec = FeatureSpec::paper_scalar();
    const SampleSet s = extract_samples(v, spec, paint);
    ASSERT_EQ(s.size(), 2u);
    EXPECT_EQ(s.inputs, 11);
    // Painted voxels come in index order: (6, 4, 1) before (2, 2, 3).
    EXPECT_EQ(s.row(0)[0], 6 + 40 + 100);
    EXPECT_EQ(s.labels[0], 0);
    EXPECT_EQ(s.groups[0], 8);
    EXPECT_EQ(s.row(1)[0], 2 + 20 + 300);
    EXPECT_EQ(s.labels[1], 1);
    EXPECT_EQ(s.groups[1], 7);
}

namespace {
void expect_same_samples(const SampleSet& a, const SampleSet& b, const std::string& when) {
    EXPECT_EQ(a.inputs, b.inputs) << when;
    EXPECT_EQ(a.features, b.features) << when;
    EXPECT_EQ(a.labels, b.labels) << when;
    EXPECT_EQ(a.groups, b.groups) << when;
}
}  // namespace

// Samples follow the paint stroke by stroke, as a full extraction would give
// them, through overwriting, erasing and reverting.
TEST(PaintSamples, IncrementalSamplesEqualAFullExtraction) {
    const auto v = testing::make_volume(
        16, [](int x, int y, int z) { return float((x * 7 + y * 13 + z * 29) % 31); });
    const FeatureSpec spec = FeatureSpec::paper_scalar();
    PaintLayer paint(v.dims());
    PaintSamples samples(v, spec);
    std::vector<std::vector<VoxelChange>> history;
    std::uint64_t r = 15;
    const auto next = [&r](std::uint64_t n) {
        r = r * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<std::int64_t>((r >> 33) % n);
    };
    for (int i = 0; i < 60; ++i) {
        const Paint p = i % 5 == 4 ? Paint::None : (i % 2 ? Paint::Material : Paint::Background);
        const Stroke s{
            static_cast<int>(next(3)), {next(16), next(16), next(16)}, double(next(5)), p};
        history.emplace_back();
        paint.apply(s, i, history.back());
        samples.update(paint, history.back());
        expect_same_samples(samples.samples(), extract_samples(v, spec, paint),
                            "after stroke " + std::to_string(i));
    }
    EXPECT_GT(samples.size(), 0u);
    for (int i = 59; i >= 30; --i) {  // undo half of them
        paint.revert(history[i]);
        samples.update(paint, history[i]);
        expect_same_samples(samples.samples(), extract_samples(v, spec, paint),
                            "after reverting stroke " + std::to_string(i));
    }
    PaintSamples fresh(v, spec);
    fresh.rebuild(paint);
    expect_same_samples(fresh.samples(), samples.samples(), "rebuilt");
}

TEST(PaintLayer, ApplyListsOnlyVoxelsThatChanged) {
    PaintLayer paint({10, 10, 10});
    std::vector<VoxelChange> changes;
    EXPECT_EQ(paint.apply({2, {5, 5, 5}, 1.0, Paint::Material}, 0, changes), 5);
    EXPECT_EQ(changes.size(), 5u);
    changes.clear();
    paint.apply({2, {5, 5, 5}, 1.0, Paint::Material}, 0, changes);  // the same again
    EXPECT_TRUE(changes.empty());
    paint.apply({2, {5, 5, 5}, 0.0, Paint::None}, 1, changes);
    ASSERT_EQ(changes.size(), 1u);
    EXPECT_EQ(changes[0].paint, Paint::Material);
    paint.revert(changes);
    EXPECT_EQ(paint.at(5, 5, 5), Paint::Material);
    EXPECT_EQ(paint.stroke_at(5, 5, 5), 0);
}

// A layer holds its paint, not the volume: a 4096^3 grid (68 G voxels, 340 GB as a dense layer)
// takes a stroke at once, and counts, undo and the plane's painted voxels work as on a small one.
TEST(PaintLayer, ALayerOverAHugeGridHoldsOnlyItsPaint) {
    PaintLayer paint({4096, 4096, 4096});
    std::vector<VoxelChange> changes;
    const std::int64_t touched =
        paint.apply({1, {2000, 3000, 1000}, 40.0, Paint::Material}, 0, changes);
    EXPECT_GT(touched, 5000);
    EXPECT_EQ(paint.count(Paint::Material), touched);
    EXPECT_EQ(paint.count(Paint::None), std::int64_t(4096) * 4096 * 4096 - touched);
    EXPECT_EQ(paint.at(2000, 3000, 1000), Paint::Material);
    EXPECT_EQ(paint.at(2000, 3001, 1000), Paint::None);
    EXPECT_EQ(std::int64_t(paint.painted_on_plane(1, 3000).size()), touched);
    EXPECT_TRUE(paint.painted_on_plane(1, 2999).empty());
    paint.revert(changes);
    EXPECT_EQ(paint.count(Paint::Material), 0);
    EXPECT_TRUE(paint.painted().empty());
}

// painted_on_plane lists exactly what a scan of the plane finds, in ascending order.
TEST(PaintLayer, ThePaintedVoxelsOfAPlaneAreThoseAScanFinds) {
    const Dims d{12, 9, 7};
    PaintLayer paint(d);
    paint.apply({0, {4, 4, 3}, 3.0, Paint::Material}, 0);
    paint.apply({1, {5, 4, 3}, 2.0, Paint::Background}, 1);
    paint.apply({2, {6, 2, 3}, 2.5, Paint::Material}, 2);
    paint.apply({2, {6, 2, 3}, 1.0, Paint::None}, 3);
    for (int axis = 0; axis < 3; ++axis) {
        const std::int64_t extent[3] = {d.x, d.y, d.z};
        for (std::int64_t index = 0; index < extent[axis]; ++index) {
            std::vector<std::int64_t> scan;
            for (std::int64_t z = 0; z < d.z; ++z)
                for (std::int64_t y = 0; y < d.y; ++y)
                    for (std::int64_t x = 0; x < d.x; ++x) {
                        const std::int64_t at[3] = {x, y, z};
                        if (at[axis] == index && paint.at(x, y, z) != Paint::None)
                            scan.push_back((z * d.y + y) * d.x + x);
                    }
            EXPECT_EQ(paint.painted_on_plane(axis, index), scan) << axis << " " << index;
        }
    }
    EXPECT_EQ(paint.count(Paint::Material) + paint.count(Paint::Background),
              std::int64_t(paint.painted().size()));
}

}  // namespace volpaint

namespace volpaint {
namespace {

// The window says "not material"; a stroke file may say it too.
TEST(Strokes, NotMaterialIsTheBackgroundPaint) {
    const StrokeFile f = parse_strokes(
        R"({"format": "volpaint-strokes/1", "strokes": [
            {"axis": 2, "center": [4, 4, 4], "radius": 2, "paint": "not material"},
            {"axis": 2, "center": [5, 5, 5], "radius": 2, "paint": "background"}]})",
        "inline.json");
    ASSERT_EQ(f.strokes.size(), 2u);
    EXPECT_EQ(f.strokes[0].paint, Paint::Background);
    EXPECT_EQ(f.strokes[1].paint, Paint::Background);
}

}  // namespace
}  // namespace volpaint
