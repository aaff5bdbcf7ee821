// Weight versions through the frame loop: a new version uploads uniforms (and changes the image),
// an unchanged one uploads and rebuilds nothing; weight files round-trip and fail clearly.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "common/session/weight_set_io.h"
#include "render_fixtures.h"
#include "renderer/band_network.h"
#include "renderer/frame_loop.h"
#include "renderer/osmesa_context.h"

namespace volpaint {
namespace {

std::string scratch(const std::string& name) {
    std::filesystem::create_directories(VOLPAINT_SCRATCH_DIR);
    return std::string(VOLPAINT_SCRATCH_DIR) + "/" + name;
}

// Serves whatever the test put in it, like a trainer between two polls.
class ScriptedSource final : public WeightSource {
  public:
    std::vector<WeightSet> weights;
    std::vector<WeightSet> poll() override { return weights; }
    std::string state() const override { return "scripted"; }
};

struct LoopFixture {
    FeatureSpec spec = FeatureSpec::paper_scalar();
    OsMesaContext context{48, 48};
    VolumeRenderer renderer{context};
    ScriptedSource source;
    std::ostringstream log;

    LoopFixture() { renderer.set_scene(test::live_scene(test::small_head(24), spec, 4, 0.3f)); }
    std::vector<std::uint8_t> frame() {
        FrameLoopOptions one;
        one.frames = 1;
        run_frame_loop(context, renderer, source, one, log);
        return renderer.read_rgb();
    }
};

TEST(RenderWeights, NewVersionUploadsUniformsOnlyAndChangesTheImage) {
    LoopFixture f;
    f.source.weights = {make_band_network(f.spec, 70, 135, 4, 1, 1)};
    const auto first = f.frame();
    const RenderCounters after_first = f.renderer.counters();
    EXPECT_EQ(after_first.weight_uploads, 1);
    f.source.weights = {make_band_network(f.spec, 190, 250, 4, 1, 2)};  // the skull instead
    const auto second = f.frame();
    const RenderCounters c = f.renderer.counters();
    EXPECT_EQ(c.weight_uploads, 2);
    EXPECT_EQ(c.program_builds, after_first.program_builds);
    EXPECT_EQ(c.texture_uploads, after_first.texture_uploads);
    EXPECT_NE(first, second);
    EXPECT_EQ(f.renderer.weight_version(), 2u);
}

TEST(RenderWeights, UnchangedVersionRebuildsAndUploadsNothing) {
    LoopFixture f;
    f.source.weights = {make_band_network(f.spec, 70, 135, 4, 1, 7)};
    const auto first = f.frame();
    const RenderCounters before = f.renderer.counters();
    const auto again = f.frame();
    const auto third = f.frame();
    const RenderCounters after = f.renderer.counters();
    EXPECT_EQ(after.weight_uploads, before.weight_uploads);
    EXPECT_EQ(after.program_builds, before.program_builds);
    EXPECT_EQ(after.texture_uploads, before.texture_uploads);
    EXPECT_EQ(after.frames, before.frames + 2);
    EXPECT_EQ(first, again);
    EXPECT_EQ(again, third);
}

TEST(RenderWeights, OtherMaterialsAndWrongShapesAreHandled) {
    LoopFixture f;
    WeightSet other = make_band_network(f.spec, 70, 135, 4, 9, 1);  // no such live material
    EXPECT_FALSE(f.renderer.update_weights(other));
    WeightSet wrong = make_band_network(FeatureSpec::paper_rgb(6), 70, 135, 4, 1, 3);
    EXPECT_THROW(f.renderer.update_weights(wrong), std::invalid_argument);
    // A new hidden count is a new network shape: the shader is regenerated once.
    const int builds = f.renderer.counters().program_builds;
    EXPECT_TRUE(f.renderer.update_weights(make_band_network(f.spec, 70, 135, 9, 1, 4)));
    EXPECT_EQ(f.renderer.counters().program_builds, builds + 1);
    EXPECT_NE(f.renderer.fragment_source().find("9 hidden units"), std::string::npos);
}

TEST(RenderWeights, FileSourceServesASavedWeightFile) {
    const FeatureSpec spec = FeatureSpec::paper_scalar();
    const std::vector<WeightSet> sets = {make_band_network(spec, 70, 135, 5, 1, 3),
                                         test::random_weights(spec, 3, 4, 8, 2)};
    const std::string path = scratch("render_weights.json");
    save_weights_json(path, sets, spec);
    const WeightFile file = load_weights_json(path);
    ASSERT_TRUE(file.spec.has_value());
    EXPECT_EQ(*file.spec, spec);
    EXPECT_EQ(file.weight_sets, sets);
    FileWeightSource source(path);
    EXPECT_EQ(source.poll(), sets);
    EXPECT_NE(source.state().find("render_weights.json"), std::string::npos);
}

void expect_error_naming_file(const std::string& path, const std::string& reason) {
    try {
        load_weights_json(path);
        FAIL() << "expected an error for " << path;
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(path), std::string::npos) << what;
        EXPECT_NE(what.find(reason), std::string::npos) << what;
    }
}

TEST(RenderWeights, BadWeightFilesNameTheFileAndReason) {
    expect_error_naming_file(scratch("no_such_weights.json"), "cannot open");
    const auto write = [](const std::string& name, const std::string& text) {
        const std::string p = scratch(name);
        std::ofstream(p) << text;
        return p;
    };
    expect_error_naming_file(write("w_garbage.json", "{not json"), "not JSON");
    expect_error_naming_file(write("w_format.json", R"({"format": "other"})"),
                             "not a volpaint-weights/1");
    expect_error_naming_file(
        write("w_shape.json",
              R"({"format": "volpaint-weights/1", "weight_sets": [{"material_id": 1, "version": 1,
                  "inputs": 2, "hidden": 1, "w1": [1], "b1": [0], "w2": [1], "b2": 0}]})"),
        "do not fit");
    expect_error_naming_file(
        write("w_missing.json",
              R"({"format": "volpaint-weights/1", "weight_sets": [{"material_id": 1}]})"),
        "weight set 0");
    expect_error_naming_file(
        write("w_spec.json",
              R"({"format": "volpaint-weights/1", "spec": {"channels": 1, "value": true,
                  "gradient": false, "neighbours": 0, "position": false},
                  "weight_sets": [{"material_id": 1, "version": 1, "inputs": 2, "hidden": 1,
                  "w1": [1, 2], "b1": [0], "w2": [1], "b2": 0}]})"),
        "the spec has 1");
}

}  // namespace
}  // namespace volpaint
