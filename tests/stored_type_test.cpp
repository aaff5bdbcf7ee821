// Equal voxels must classify equally whatever type stored them: a uint8 file and a uint16 file
// holding the same values (what dcm2niix makes of a uint8 DICOM series) give the same samples, the
// same normalisation and, trained the same number of steps from the same seed, the same weights.
#include <filesystem>
#include <memory>

#include <gtest/gtest.h>

#include "common/features/feature_spec_text.h"
#include "common/features/normalisation.h"
#include "common/learning/network_trainer.h"
#include "common/volume/phantom.h"
#include "common/volume/volume_io.h"
#include "tests/scratch_dir.h"
#include "trainer/engine/engine.h"

namespace volpaint {
namespace {

// A fixed step count, not a time: how far a timed run gets depends on the machine's load.
constexpr int kSteps = 400;

std::vector<Stroke> brain_and_background_strokes() {
    return {{2, {16, 16, 16}, 4, Paint::Material},
            {0, {16, 14, 18}, 3, Paint::Material},
            {2, {2, 2, 16}, 2, Paint::Background},
            {2, {29, 29, 16}, 2, Paint::Background},
            {1, {16, 16, 3}, 2, Paint::Background}};
}

struct Trained {
    Normalisation normalisation;
    SampleSet samples;
    std::vector<float> parameters;
};

Trained train_steps(const std::string& path, const FeatureSpec& spec, TrainingOptions options) {
    auto volume = std::make_shared<const Volume>(load_volume(path));
    Engine engine(volume, spec, options);
    engine.paint(brain_and_background_strokes(), false);
    Trained t{normalisation_from_volume(*volume, spec), engine.live_samples(), {}};
    NetworkTrainer trainer(spec, t.normalisation, options);
    trainer.set_samples(t.samples);
    for (int i = 0; i < kSteps; ++i) trainer.step();
    const auto p = trainer.network().parameters();
    t.parameters.assign(p.begin(), p.end());
    return t;
}

TEST(StoredType, Uint8AndUint16WithEqualVoxelsTrainToEqualWeights) {
    const auto dir = testing::scratch_dir();
    const Volume head = make_head_phantom(32, 3).volume;
    const std::string narrow = (dir / "head_u8.nii").string();
    const std::string wide = (dir / "head_u16.nii.gz").string();
    write_nifti(narrow, head, {.datatype = DataType::UInt8});
    write_nifti(wide, head, {.datatype = DataType::UInt16});
    ASSERT_EQ(load_volume(narrow).source.datatype, DataType::UInt8);
    ASSERT_EQ(load_volume(wide).source.datatype, DataType::UInt16);
    for (const char* spec_text : {"value", "recommended"}) {
        const FeatureSpec spec = parse_feature_spec(spec_text);
        const TrainingOptions options{.hidden = 8, .seed = 5};
        const Trained a = train_steps(narrow, spec, options);
        const Trained b = train_steps(wide, spec, options);
        EXPECT_EQ(a.normalisation, b.normalisation) << spec_text;
        EXPECT_EQ(a.samples.size(), b.samples.size()) << spec_text;
        EXPECT_EQ(a.parameters, b.parameters) << spec_text << ": the stored type changed training";
    }
}

}  // namespace
}  // namespace volpaint
