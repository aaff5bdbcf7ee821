// The label map where materials nest (trainer/batch/exports.h): a structure painted inside
// another keeps its voxels, since the material listed later wins where both are at p >= 0.5.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/volume/volume_io.h"
#include "scratch_dir.h"
#include "tests/volume_values.h"
#include "trainer/batch/exports.h"

namespace volpaint {
namespace {

// One value input: p = sig(w2 * sig(1e4 * (value - threshold)) - w2 / 2), so p is
// sig(w2 / 2) above the threshold and sig(-w2 / 2) below it.
std::shared_ptr<const WeightSet> above(float threshold, float w2) {
    return std::make_shared<const WeightSet>(WeightSet{.material_id = 0,
                                                       .version = 1,
                                                       .inputs = 1,
                                                       .hidden = 1,
                                                       .w1 = {1e4f},
                                                       .b1 = {-1e4f * threshold},
                                                       .w2 = {w2},
                                                       .b2 = -0.5f * w2,
                                                       .box = {}});
}

// One value input per voxel of `values`, along x; materials field by field (GCC warns of
// designated initialisers around MaterialStyle's string).
ExportSource source_of(std::vector<float> values,
                       std::vector<std::pair<std::string, std::shared_ptr<const WeightSet>>> mats) {
    ExportSource s;
    auto volume = std::make_shared<Volume>(Dims{std::int64_t(values.size()), 1, 1}, 1);
    std::copy(values.begin(), values.end(), volume->floats().begin());
    s.volume = volume;
    s.spec.gradient = false;
    s.spec.neighbours = 0;
    s.spec.position = false;
    for (auto& [name, weights] : mats) {
        ExportMaterial m;
        m.style.name = name;
        m.weights = weights;
        s.materials.push_back(std::move(m));
    }
    return s;
}

TEST(ExportLabels, TheInnerMaterialListedLaterKeepsItsVoxels) {
    // A brain (value >= 1) with a thalamus (value 2) inside it. The brain is surer of the
    // thalamus voxels (p 1) than the thalamus is (p 0.82): the most probable would give them
    // all to the brain.
    const ExportSource source = source_of(
        {0, 0, 1, 1, 2, 2, 1, 0}, {{"brain", above(0.5f, 1e4f)}, {"thalamus", above(1.5f, 3.0f)}});
    const auto dir = testing::scratch_dir();
    const std::string path = (dir / "labels.nii.gz").string();
    export_labels(source, path);
    const Volume labels = load_volume(path);
    const std::vector<float> expected = {0, 0, 1, 1, 2, 2, 1, 0};
    EXPECT_EQ(test::values_of(labels), expected);
}

TEST(ExportLabels, AMaterialWithoutWeightsLabelsNothing) {
    const ExportSource source =
        source_of({0, 1, 2, 0}, {{"brain", above(0.5f, 1e4f)}, {"untrained", nullptr}});
    const auto dir = testing::scratch_dir();
    const std::string path = (dir / "labels.nii").string();
    export_labels(source, path);
    const std::vector<float> expected = {0, 1, 1, 0};
    EXPECT_EQ(test::values_of(load_volume(path)), expected);
}

}  // namespace
}  // namespace volpaint
