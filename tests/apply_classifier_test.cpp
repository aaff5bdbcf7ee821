// Batch mode (trainer/apply_classifier.h): saved weights applied to a volume export what the
// session that trained them exports; weights that cannot read the volume are refused by name.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/session/weight_set_io.h"
#include "common/volume/phantom.h"
#include "common/volume/volume_io.h"
#include "scratch_dir.h"
#include "trainer/apply_classifier.h"
#include "trainer/engine.h"
#include "trainer/exports.h"

namespace volpaint {
namespace {

// Field by field: GCC 12 warns of designated initialisers around LoadOptions' strings.
ApplyOptions apply_options(const std::filesystem::path& dir, const std::string& volume,
                           const std::string& probability, const std::string& labels = {}) {
    ApplyOptions o;
    o.weights = (dir / "w.json").string();
    o.volume = (dir / volume).string();
    o.export_probability = probability.empty() ? "" : (dir / probability).string();
    o.export_labels = labels.empty() ? "" : (dir / labels).string();
    return o;
}

// A phantom head painted with one disk of each paint and trained until its first weights.
std::unique_ptr<Engine> trained_engine(std::shared_ptr<const Volume> volume) {
    auto engine = std::make_unique<Engine>(volume, FeatureSpec::paper_scalar(), TrainingOptions{});
    const Dims d = volume->dims();
    engine->paint(Stroke{
        .axis = 2, .center = {d.x / 2, d.y / 2, d.z / 2}, .radius = 3, .paint = Paint::Material});
    engine->paint(
        Stroke{.axis = 2, .center = {2, 2, d.z / 2}, .radius = 2, .paint = Paint::Background});
    engine->start_training();
    EXPECT_TRUE(engine->wait_for_new_weights(0, std::chrono::seconds(30)));
    engine->pause_training();
    engine->refresh_weights();
    return engine;
}

TEST(ApplyClassifier, ExportsWhatTheTrainingSessionExports) {
    const auto dir = testing::scratch_dir();
    auto volume = std::make_shared<const Volume>(make_head_phantom(32, 5).volume);
    write_nifti((dir / "head.nii.gz").string(), *volume, {.datatype = DataType::UInt8});
    auto engine =
        trained_engine(std::make_shared<const Volume>(load_volume((dir / "head.nii.gz").string())));
    export_weights(*engine, (dir / "w.json").string());
    export_probabilities(*engine, (dir / "session.nii.gz").string());
    apply_classifier(apply_options(dir, "head.nii.gz", "applied.nii.gz", "labels.nii.gz"));
    const Volume a = load_volume((dir / "session.nii.gz").string());
    const Volume b = load_volume((dir / "applied.nii.gz").string());
    EXPECT_EQ(a.data(), b.data());
    EXPECT_TRUE(std::filesystem::exists(dir / "labels.nii.gz"));
}

TEST(ApplyClassifier, ARgbVolumeIsRefusedByItsChannels) {
    const auto dir = testing::scratch_dir();
    auto volume = std::make_shared<const Volume>(make_head_phantom(24, 5).volume);
    auto engine = trained_engine(volume);
    export_weights(*engine, (dir / "w.json").string());
    Volume rgb(Dims{24, 24, 24}, 3);
    write_nifti((dir / "rgb.nii.gz").string(), rgb, {});
    try {
        apply_classifier(apply_options(dir, "rgb.nii.gz", "p.nii.gz"));
        FAIL() << "a 1-channel classifier was applied to an RGB volume";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("3"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("rgb.nii.gz"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "p.nii.gz"));
}

TEST(ApplyClassifier, WeightsWithoutAFeatureSpecAreRefused) {
    const auto dir = testing::scratch_dir();
    auto volume = std::make_shared<const Volume>(make_head_phantom(24, 5).volume);
    write_nifti((dir / "head.nii.gz").string(), *volume, {.datatype = DataType::UInt8});
    auto engine = trained_engine(volume);
    save_weights_json((dir / "w.json").string(), engine->weights());  // no spec recorded
    EXPECT_THROW(apply_classifier(apply_options(dir, "head.nii.gz", "p.nii.gz")),
                 std::invalid_argument);
}

}  // namespace
}  // namespace volpaint
