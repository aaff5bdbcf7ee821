// A .nii.gz whose voxels exceed the memory budget is converted to BigDataViewer streamed
// (trainer/batch/convert_to_bdv.h, common/volume/streamed_nifti_source.h): inflated front to back
// into the writer a slab of planes at a time, it gives the pyramid the same file loaded whole
// gives, voxel for voxel at every level, for files whose planes run along z, backwards, or along
// another axis, and for float voxels (a first pass for their range); a conversion stopped by its
// flag continues on the next run; a cut file is refused naming it.
#include <atomic>
#include <filesystem>

#include <gtest/gtest.h>

#include "common/base/volume_error.h"
#include "common/volume/bdv_writer.h"
#include "common/volume/brick_grid.h"
#include "common/volume/hdf5_source.h"
#include "common/volume/streamed_nifti_source.h"
#include "common/volume/volume_io.h"
#include "tests/scratch_dir.h"
#include "trainer/batch/convert_to_bdv.h"

namespace volpaint {
namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kSmallBudget = std::uint64_t{1} << 20;  // below the files' 5.6 MiB

// 150 x 133 x 140: several slabs of 64 planes, the last one short, along every axis.
std::string write_gz(const fs::path& path, const std::array<std::array<float, 4>, 3>& srow,
                     DataType type = DataType::UInt16) {
    Volume v(Dims{150, 133, 140}, 1, {0.5f, 0.75f, 1.0f});
    for (std::size_t i = 0; i < v.floats().size(); ++i) {
        const auto n = static_cast<std::int64_t>(i);
        v.floats()[i] = static_cast<float>((n * 37 + (n / 150) * 11 + (n / 19950) * 5) % 6007);
        if (type == DataType::Float32) v.floats()[i] = v.floats()[i] * 0.37f - 20.0f;
    }
    v.orientation.sform_code = 1;
    v.orientation.srow = srow;
    write_nifti(path.string(), v, {.datatype = type});
    return path.string();
}

const std::array<std::array<float, 4>, 3> kRas{{{0.5f, 0, 0, 1}, {0, 0.75f, 0, 2}, {0, 0, 1, 3}}};
// Planes running from the top down: the write goes through z backwards.
const std::array<std::array<float, 4>, 3> kDown{{{0.5f, 0, 0, 1}, {0, 0.75f, 0, 2}, {0, 0, -1, 3}}};
// File axis 0 runs forward (+y), 1 up (+z), 2 right (+x): the planes are slabs along x.
const std::array<std::array<float, 4>, 3> kPermuted{
    {{0, 0, 1, 1}, {0.5f, 0, 0, 2}, {0, 0.75f, 0, 3}}};

std::vector<std::vector<std::byte>> levels_of(const std::string& xml) {
    const auto source = open_hdf5_source(xml);
    std::vector<std::vector<std::byte>> levels;
    for (std::size_t k = 0; k < source->layout().levels.size(); ++k) {
        const Dims& d = source->layout().levels[k].dims;
        levels.emplace_back(static_cast<std::size_t>(d.count()) * 2);
        source->read(static_cast<int>(k), {{0, 0, 0}, {d.x, d.y, d.z}}, levels.back());
    }
    return levels;
}

BdvConversion convert(const std::string& in, const std::string& out, std::uint64_t budget,
                      const ConvertProgress& progress = {}, const std::atomic<bool>* stop = {}) {
    return convert_to_bdv(in, out, {.memory_budget = budget}, progress, stop);
}

TEST(StreamedConversion, GivesThePyramidOfTheFileLoadedWhole) {
    const auto dir = testing::scratch_dir();
    int n = 0;
    for (const auto& srow : {kRas, kDown, kPermuted}) {
        SCOPED_TRACE("orientation " + std::to_string(n));
        const std::string in = write_gz(dir / ("v" + std::to_string(n++) + ".nii.gz"), srow);
        const std::string whole = (dir / "whole.xml").string(),
                          streamed = (dir / "streamed.xml").string();
        EXPECT_FALSE(convert(in, whole, 0).streamed);
        const BdvConversion s = convert(in, streamed, kSmallBudget);
        EXPECT_TRUE(s.streamed);
        // A slab of 64 planes (2.5 MB) is held although the budget is 1 MiB, and said so.
        ASSERT_EQ(s.notes.size(), 1u);
        EXPECT_NE(s.notes[0].find("more than the memory budget of 1 MiB"), std::string::npos)
            << s.notes[0];
        const SourceLayout whole_layout = open_hdf5_source(whole)->layout();
        EXPECT_EQ(s.summary, "wrote " + streamed + ": " + to_string(whole_layout.dims()) +
                                 ", 3 levels, the top " + to_string(whole_layout.levels[2].dims));
        const auto a = levels_of(whole), b = levels_of(streamed);
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t k = 0; k < a.size(); ++k) EXPECT_TRUE(a[k] == b[k]) << "level " << k;
    }
}

TEST(StreamedConversion, FloatVoxelsAreQuantisedAlikeStreamed) {
    const auto dir = testing::scratch_dir();
    const std::string in = write_gz(dir / "f.nii.gz", kDown, DataType::Float32);
    const std::string whole = (dir / "whole.xml").string(), streamed = (dir / "s.xml").string();
    const auto w = convert(in, whole, 0);
    // 11 MB of float voxels over 8 MiB; a slab of 64 planes (5 MB) within it.
    const auto s = convert(in, streamed, std::uint64_t{8} << 20);
    EXPECT_TRUE(s.streamed);
    ASSERT_EQ(s.notes.size(), 1u);
    EXPECT_EQ(w.notes, s.notes);
    EXPECT_TRUE(levels_of(whole) == levels_of(streamed));
}

TEST(StreamedConversion, AStoppedConversionContinuesOnTheNextRun) {
    const auto dir = testing::scratch_dir();
    const std::string in = write_gz(dir / "v.nii.gz", kRas);
    const std::string whole = (dir / "whole.xml").string(), cut = (dir / "cut.xml").string();
    convert(in, whole, kSmallBudget);
    std::atomic<bool> stop = false;
    EXPECT_THROW(convert(
                     in, cut, kSmallBudget,
                     [&](const std::string&, double f) {
                         if (f > 0.5) stop = true;
                     },
                     &stop),
                 ConversionStopped);
    EXPECT_FALSE(fs::exists(cut));
    EXPECT_TRUE(fs::exists(bdv_hdf5_path(cut) + ".partial"));
    double first = -1;
    convert(in, cut, kSmallBudget, [&](const std::string&, double f) {
        if (first < 0) first = f;
    });
    EXPECT_GT(first, 0.5) << "the second run started over";
    EXPECT_TRUE(levels_of(whole) == levels_of(cut));
}

TEST(StreamedConversion, TheSourceInflatesTheFileOnceReadInItsPlaneOrder) {
    const auto dir = testing::scratch_dir();
    for (const auto& srow : {kRas, kDown, kPermuted}) {
        const std::string in = write_gz(dir / "v.nii.gz", srow);
        const Volume want = load_volume(in);
        const StreamedNiftiSource source(in);
        ASSERT_EQ(source.layout().dims(), want.dims());
        EXPECT_EQ(source.layout().spacing, want.spacing());
        const Dims d = want.dims();
        std::vector<std::byte> all(static_cast<std::size_t>(d.count()) * 2), brick;
        BdvWriteOptions order{.slab_axis = source.plane_axis(),
                              .slab_descending = source.planes_descending()};
        const BrickGrid grid(d);
        for (std::int64_t i = 0; i < grid.brick_count(); ++i) {
            const VoxelBox box = bdv_chunk_box(d, i, order);
            brick.resize(static_cast<std::size_t>(box.count()) * 2);
            source.read(0, box, brick);
            std::size_t at = 0;
            for (std::int64_t z = box.lo[2]; z < box.hi[2]; ++z)
                for (std::int64_t y = box.lo[1]; y < box.hi[1];
                     ++y, at += 2 * (box.hi[0] - box.lo[0]))
                    std::copy_n(brick.begin() + static_cast<std::ptrdiff_t>(at),
                                2 * (box.hi[0] - box.lo[0]),
                                all.begin() + 2 * ((z * d.y + y) * d.x + box.lo[0]));
        }
        EXPECT_EQ(source.stream_starts(), 1);
        EXPECT_TRUE(std::equal(all.begin(), all.end(), want.stored().begin(), want.stored().end()));
    }
}

TEST(StreamedConversion, ACutFileIsRefusedNamingIt) {
    const auto dir = testing::scratch_dir();
    const std::string in = write_gz(dir / "v.nii.gz", kRas);
    fs::resize_file(in, fs::file_size(in) / 2);
    try {
        convert(in, (dir / "out.xml").string(), kSmallBudget);
        ADD_FAILURE() << "a cut .nii.gz was converted";
    } catch (const VolumeError& e) {
        EXPECT_NE(std::string(e.what()).find(in), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir / "out.xml"));
}

}  // namespace
}  // namespace volpaint
