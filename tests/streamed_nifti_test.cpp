// write_nifti of FloatPlanes (common/volume/volume_io.h), how exports write a probability a slab
// at a time: the file reads back as the whole-volume write of the same voxels, compressed or
// not, over slabs that do not divide the planes evenly; a source that throws leaves no file.
#include <filesystem>
#include <stdexcept>

#include <gtest/gtest.h>

#include "common/volume/phantom.h"
#include "common/volume/volume_io.h"
#include "tests/scratch_dir.h"
#include "tests/volume_values.h"

namespace volpaint {
namespace {

// Planes of a phantom, as a classifier would hand them out.
FloatPlanes planes_of(const Volume& v) {
    return {v.dims(), v.spacing(), v.orientation,
            [&v](std::int64_t first, std::int64_t last, std::span<float> out) {
                const std::int64_t plane = v.dims().x * v.dims().y;
                ASSERT_EQ(out.size(), std::size_t((last - first) * plane));
                std::copy_n(test::values_of(v).begin() + first * plane, out.size(), out.begin());
            }};
}

TEST(StreamedNifti, ReadsBackAsTheWholeVolumeWrite) {
    const auto dir = testing::scratch_dir();
    // 301 x 223 planes: 8 MiB slabs of 31 planes leave a short last slab.
    Volume v(Dims{301, 223, 75}, 1, Spacing{0.5f, 0.75f, 2.0f});
    for (std::size_t i = 0; i < v.floats().size(); ++i)
        v.floats()[i] = float(i % 977) / 977.0f + (i % 3 == 0 ? 1e-7f : 0.0f);
    v.orientation = make_head_phantom(8, 1).volume.orientation;
    for (const char* ext : {".nii", ".nii.gz"}) {
        const auto streamed = (dir / (std::string("s") + ext)).string();
        const auto whole = (dir / (std::string("w") + ext)).string();
        double last_progress = 0;
        write_nifti(streamed, planes_of(v), [&](double f) {
            EXPECT_GE(f, last_progress);
            last_progress = f;
        });
        EXPECT_DOUBLE_EQ(last_progress, 1.0);
        write_nifti(whole, v);
        const Volume a = load_volume(streamed), b = load_volume(whole);
        EXPECT_EQ(a.dims(), v.dims()) << ext;
        EXPECT_EQ(test::values_of(a), test::values_of(b)) << ext;
        EXPECT_EQ(test::values_of(a), test::values_of(v)) << ext;
        EXPECT_EQ(a.spacing(), b.spacing()) << ext;
    }
}

TEST(StreamedNifti, ASourceThatThrowsLeavesNoFile) {
    const auto dir = testing::scratch_dir();
    const Volume v = make_head_phantom(64, 2).volume;
    FloatPlanes source = planes_of(v);
    // After the header is written: a cancel mid-export.
    source.planes = [](std::int64_t, std::int64_t, std::span<float>) {
        throw std::runtime_error("stopped");
    };
    EXPECT_THROW(write_nifti((dir / "p.nii.gz").string(), source), std::runtime_error);
    EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace volpaint
