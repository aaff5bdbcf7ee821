// Batch mode (trainer/batch/apply_classifier.h): saved weights applied to a volume export what the
// session that trained them exports; weights that cannot read the volume are refused by name.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/session/weight_set_io.h"
#include "common/volume/phantom.h"
#include "common/volume/volume_io.h"
#include "scratch_dir.h"
#include "tests/volume_values.h"
#include "trained_engine.h"
#include "trainer/batch/apply_classifier.h"
#include "trainer/batch/exports.h"
#include "trainer/engine/engine.h"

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

TEST(ApplyClassifier, ExportsWhatTheTrainingSessionExports) {
    const auto dir = testing::scratch_dir();
    auto volume = std::make_shared<const Volume>(make_head_phantom(32, 5).volume);
    write_nifti((dir / "head.nii.gz").string(), *volume, {.datatype = DataType::UInt8});
    auto engine = test::trained_engine(
        std::make_shared<const Volume>(load_volume((dir / "head.nii.gz").string())));
    export_weights(export_source(*engine), (dir / "w.json").string());
    export_probabilities(export_source(*engine), (dir / "session.nii.gz").string());
    apply_classifier(apply_options(dir, "head.nii.gz", "applied.nii.gz", "labels.nii.gz"));
    const Volume a = load_volume((dir / "session.nii.gz").string());
    const Volume b = load_volume((dir / "applied.nii.gz").string());
    EXPECT_EQ(test::values_of(a), test::values_of(b));
    EXPECT_TRUE(std::filesystem::exists(dir / "labels.nii.gz"));
}

// A volume over the memory budget, read in place (an uncompressed .nii), is classified a slab of
// planes at a time through windows: its probabilities and labels equal those of the volume held
// whole, voxel for voxel.
TEST(ApplyClassifier, AVolumeOverTheBudgetIsStreamedToTheSameExports) {
    const auto dir = testing::scratch_dir();
    auto volume = std::make_shared<const Volume>(make_head_phantom(72, 5).volume);
    write_nifti((dir / "head.nii").string(), *volume, {.datatype = DataType::UInt8});
    auto engine = test::trained_engine(
        std::make_shared<const Volume>(load_volume((dir / "head.nii").string())));
    export_weights(export_source(*engine), (dir / "w.json").string());
    apply_classifier(apply_options(dir, "head.nii", "whole_p.nii", "whole_l.nii"));
    ApplyOptions streamed = apply_options(dir, "head.nii", "streamed_p.nii", "streamed_l.nii");
    streamed.load.memory_budget = 64 << 10;  // 64 KiB: the 373 KB volume is read in pieces
    ::testing::internal::CaptureStdout();
    apply_classifier(streamed);
    EXPECT_NE(::testing::internal::GetCapturedStdout().find("read in pieces"), std::string::npos);
    for (const auto& [whole, piece] :
         {std::pair{"whole_p", "streamed_p"}, {"whole_l", "streamed_l"}}) {
        const Volume a = load_volume((dir / (std::string(whole) + ".nii")).string());
        const Volume b = load_volume((dir / (std::string(piece) + ".nii")).string());
        EXPECT_EQ(test::values_of(a), test::values_of(b)) << whole;
    }
}

TEST(ApplyClassifier, ARgbVolumeIsRefusedByItsChannels) {
    const auto dir = testing::scratch_dir();
    auto volume = std::make_shared<const Volume>(make_head_phantom(24, 5).volume);
    auto engine = test::trained_engine(volume);
    export_weights(export_source(*engine), (dir / "w.json").string());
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
    auto engine = test::trained_engine(volume);
    save_weights_json((dir / "w.json").string(), engine->weights());  // no spec recorded
    EXPECT_THROW(apply_classifier(apply_options(dir, "head.nii.gz", "p.nii.gz")),
                 std::invalid_argument);
}

}  // namespace
}  // namespace volpaint

namespace volpaint {
namespace {

// The window exports the slices on screen, not each material's most painted ones.
TEST(ExportSlices, AtTheSlicesGivenWhenGiven) {
    const auto dir = testing::scratch_dir();
    auto engine =
        test::trained_engine(std::make_shared<const Volume>(make_head_phantom(24, 5).volume));
    export_slices(*engine, (dir / "shown").string(), std::array<std::int64_t, 3>{5, 6, 7});
    for (const char* name :
         {"material_axis0_5.png", "material_axis1_6.png", "material_axis2_7.png"})
        EXPECT_TRUE(std::filesystem::exists(dir / "shown" / name)) << name;
}

}  // namespace
}  // namespace volpaint
