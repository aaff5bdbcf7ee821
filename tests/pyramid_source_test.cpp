// Pyramids for files that have only level 0 (common/volume/pyramid_source.h): a .nii read in
// place gets levels that are the 2x2x2 means of the level below, level 0 still the file's own
// voxels; a build stopped through its progress and run again gives the same file as one
// uninterrupted build; a changed input, a cache cut short or made for another file is rebuilt,
// never served; where the cache lives.
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <utility>

#include <gtest/gtest.h>

#include "common/base/volume_error.h"
#include "common/volume/bdv_writer.h"
#include "common/volume/brick_cache.h"
#include "common/volume/hdf5_file.h"
#include "common/volume/hdf5_source.h"
#include "common/volume/open_source.h"
#include "common/volume/pyramid.h"
#include "common/volume/pyramid_cache_path.h"
#include "common/volume/pyramid_source.h"
#include "common/volume/volume_io.h"
#include "tests/scratch_dir.h"

namespace volpaint {
namespace {

namespace fs = std::filesystem;

// Sizes that halve unevenly (odd edges at several levels); values varied enough that a wrong
// mean shows, negative ones for the signed types.
std::string write_input(const fs::path& path, DataType type, int seed = 0,
                        Dims dims = {150, 133, 71}) {
    const int channels = type == DataType::RGB24 ? 3 : 1;
    Volume v(dims, channels, {0.5f, 0.75f, 1.0f});
    const float low = type == DataType::Int16 ? -3000.0f : 0.0f;
    for (std::size_t i = 0; i < v.floats().size(); ++i) {
        const auto n = static_cast<std::int64_t>(i);
        const float spread = type == DataType::RGB24 || type == DataType::UInt8 ? 256 : 6000;
        v.floats()[i] = low + static_cast<float>((n * 37 + (n / 150) * 11 + seed * 101) %
                                                 static_cast<std::int64_t>(spread));
        if (type == DataType::Float32) v.floats()[i] = v.floats()[i] * 0.37f + 0.01f;
    }
    write_nifti(path.string(), v, {.datatype = type});
    return path.string();
}

std::vector<std::byte> read_level(const VoxelSource& source, int level) {
    const Dims& d = source.layout().levels.at(static_cast<std::size_t>(level)).dims;
    std::vector<std::byte> out(static_cast<std::size_t>(d.count()) * voxel_bytes(source.layout()));
    source.read(level, {{0, 0, 0}, {d.x, d.y, d.z}}, out);
    return out;
}

std::shared_ptr<const VoxelSource> opened(const std::string& path) {
    return std::shared_ptr<const VoxelSource>(open_source(path));
}

std::string bytes_of(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

struct Stop : std::runtime_error {
    Stop() : std::runtime_error("stop") {}
};

TEST(PyramidSource, LevelsAreTheMeansOfTheLevelBelowAndLevelZeroIsTheFile) {
    const auto dir = testing::scratch_dir();
    for (const DataType type :
         {DataType::UInt16, DataType::Int16, DataType::UInt8, DataType::Float32, DataType::RGB24}) {
        SCOPED_TRACE(to_string(type));
        const std::string input = write_input(dir / ("in-" + to_string(type) + ".nii"), type);
        const auto file = opened(input);
        ASSERT_EQ(file->layout().levels.size(), 1u);
        double last = 0;
        const auto pyramid = ensure_pyramid(file, input, [&](double f) {
            EXPECT_GE(f, last);
            last = f;
        });
        EXPECT_DOUBLE_EQ(last, 1.0);
        EXPECT_TRUE(fs::exists(input + ".pyramid.xml"));
        EXPECT_TRUE(fs::exists(input + ".pyramid.h5"));
        const SourceLayout& layout = pyramid->layout();
        const std::vector<Dims> dims = pyramid_dims(file->layout().dims());
        ASSERT_EQ(layout.levels.size(), dims.size());
        EXPECT_EQ(layout.type, file->layout().type);
        EXPECT_EQ(layout.map, file->layout().map);
        EXPECT_EQ(read_level(*pyramid, 0), read_level(*file, 0));
        for (std::size_t k = 1; k < dims.size(); ++k) {
            SCOPED_TRACE("level " + std::to_string(k));
            EXPECT_EQ(layout.levels[k].dims, dims[k]);
            EXPECT_EQ(layout.levels[k].factor[0], 1 << k);
            const auto finer = read_level(*pyramid, static_cast<int>(k - 1));
            std::vector<std::byte> means(static_cast<std::size_t>(dims[k].count()) *
                                         voxel_bytes(layout));
            downsample(finer, {{0, 0, 0}, {dims[k].x, dims[k].y, dims[k].z}}, dims[k - 1],
                       layout.type, layout.channels, means);
            EXPECT_EQ(read_level(*pyramid, static_cast<int>(k)), means);
        }
        // A second call serves the cache without building it again.
        bool built = false;
        const auto again = ensure_pyramid(file, input, [&](double) { built = true; });
        EXPECT_FALSE(built);
        EXPECT_EQ(read_level(*again, 1), read_level(*pyramid, 1));
    }
}

TEST(PyramidSource, AResumedBuildEqualsAnUninterruptedOne) {
    const auto dir = testing::scratch_dir();
    const std::string input = write_input(dir / "in.nii", DataType::UInt16);
    const auto file = opened(input);
    const std::string whole = (dir / "whole.pyramid.xml").string();
    const std::string cut = (dir / "cut.pyramid.xml").string();
    ensure_pyramid(file, input, {}, whole);
    EXPECT_THROW(ensure_pyramid(
                     file, input,
                     [](double f) {
                         if (f > 0.4) throw Stop();
                     },
                     cut),
                 Stop);
    EXPECT_FALSE(fs::exists(bdv_hdf5_path(cut)));
    EXPECT_FALSE(fs::exists(cut));
    ASSERT_TRUE(fs::exists(bdv_hdf5_path(cut) + ".partial"));
    double first = -1;
    ensure_pyramid(
        file, input,
        [&](double f) {
            if (first < 0) first = f;
        },
        cut);
    EXPECT_GT(first, 0.4) << "the second run started over";
    EXPECT_EQ(bytes_of(bdv_hdf5_path(cut)), bytes_of(bdv_hdf5_path(whole)));
    EXPECT_TRUE(fs::exists(cut));
}

TEST(PyramidSource, AChangedInputGetsARebuiltPyramid) {
    const auto dir = testing::scratch_dir();
    const fs::path path = dir / "in.nii";
    const std::string input = write_input(path, DataType::UInt16, 0);
    const auto before = ensure_pyramid(opened(input), input);
    const auto old_level1 = read_level(*before, 1);
    write_input(path, DataType::UInt16, 1);
    // Same size, the modification time moved on (a copy within the clock's tick would too).
    fs::last_write_time(path, fs::last_write_time(path) + std::chrono::seconds(5));
    const auto file = opened(input);
    bool built = false;
    const auto after = ensure_pyramid(file, input, [&](double) { built = true; });
    EXPECT_TRUE(built);
    const auto level1 = read_level(*after, 1);
    EXPECT_NE(level1, old_level1);
    const Dims d1 = after->layout().levels[1].dims;
    std::vector<std::byte> means(level1.size());
    downsample(read_level(*file, 0), {{0, 0, 0}, {d1.x, d1.y, d1.z}}, file->layout().dims(),
               DataType::UInt16, 1, means);
    EXPECT_EQ(level1, means);
}

// A .hdr/.img pair keeps its voxels in the .img: a rewritten .img under an untouched .hdr is a
// changed input.
TEST(PyramidSource, APairWhoseImageChangedGetsARebuiltPyramid) {
    const auto dir = testing::scratch_dir();
    const fs::path hdr = dir / "pair.hdr", img = dir / "pair.img";
    Volume v(Dims{90, 70, 66}, 1);
    for (std::size_t i = 0; i < v.floats().size(); ++i) v.floats()[i] = float(i % 251);
    write_nifti(hdr.string(), v, {.datatype = DataType::UInt8, .pair = true});
    const auto first = ensure_pyramid(opened(hdr.string()), hdr.string());
    const auto hdr_time = fs::last_write_time(hdr);
    for (std::size_t i = 0; i < v.floats().size(); ++i) v.floats()[i] = float(i % 239);
    write_nifti(hdr.string(), v, {.datatype = DataType::UInt8, .pair = true});
    fs::last_write_time(hdr, hdr_time);
    fs::last_write_time(img, fs::last_write_time(img) + std::chrono::seconds(5));
    bool built = false;
    const auto second =
        ensure_pyramid(opened(hdr.string()), hdr.string(), [&](double) { built = true; });
    EXPECT_TRUE(built);
    EXPECT_NE(read_level(*second, 1), read_level(*first, 1));
}

TEST(PyramidSource, ACacheCutShortOrOfAnotherFileIsRefusedByNameAndRebuilt) {
    const auto dir = testing::scratch_dir();
    const std::string input = write_input(dir / "in.nii", DataType::UInt16);
    const std::string other = write_input(dir / "other.nii", DataType::UInt16, 0, {90, 70, 66});
    const auto file = opened(input);
    const std::string xml = input + ".pyramid.xml", h5 = bdv_hdf5_path(xml);
    ensure_pyramid(file, input);
    const auto good = read_level(*open_pyramid(file, xml), 1);
    // Cut short.
    fs::resize_file(h5, fs::file_size(h5) / 2);
    try {
        open_pyramid(file, xml);
        ADD_FAILURE() << "a cut cache was opened";
    } catch (const VolumeError& e) {
        EXPECT_NE(std::string(e.what()).find(h5), std::string::npos) << e.what();
    }
    bool built = false;
    EXPECT_EQ(read_level(*ensure_pyramid(file, input, [&](double) { built = true; }), 1), good);
    EXPECT_TRUE(built);
    // Another file's pyramid under this one's name: its levels disagree in size.
    ensure_pyramid(opened(other), other);
    fs::copy_file(other + ".pyramid.h5", h5, fs::copy_options::overwrite_existing);
    try {
        open_pyramid(file, xml);
        ADD_FAILURE() << "another file's cache was opened";
    } catch (const VolumeError& e) {
        EXPECT_NE(std::string(e.what()).find(h5), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("level 1"), std::string::npos) << e.what();
    }
    built = false;
    EXPECT_EQ(read_level(*ensure_pyramid(file, input, [&](double) { built = true; }), 1), good);
    EXPECT_TRUE(built);
}

// An HDF5 file of two datasets: a cache for each, neither taken for the other's.
TEST(PyramidSource, EachDatasetOfAFileHasItsOwnCache) {
    const auto dir = testing::scratch_dir();
    const std::string path = (dir / "two.h5").string();
    {
        const hdf5::File file(path, hdf5::File::Mode::Create);
        for (const int seed : {1, 2}) {
            std::vector<std::uint8_t> voxels(80 * 90 * 100);
            for (std::size_t i = 0; i < voxels.size(); ++i)
                voxels[i] = static_cast<std::uint8_t>((i * seed * 7 + i / 100) % 251);
            file.create_dataset("/v" + std::to_string(seed), {80, 90, 100}, {40, 45, 50},
                                DataType::UInt8)
                .write({0, 0, 0}, {80, 90, 100}, DataType::UInt8, std::as_bytes(std::span(voxels)));
        }
    }
    std::vector<std::byte> level1[2];
    for (const int seed : {1, 2}) {
        const std::shared_ptr<const VoxelSource> source =
            open_hdf5_source(path, "/v" + std::to_string(seed));
        const auto pyramid = ensure_pyramid(source, path);
        EXPECT_TRUE(fs::exists(dir / ("two.h5-v" + std::to_string(seed) + ".pyramid.h5")));
        level1[seed - 1] = read_level(*pyramid, 1);
        const Dims d1 = pyramid->layout().levels[1].dims;
        std::vector<std::byte> means(level1[seed - 1].size());
        downsample(read_level(*source, 0), {{0, 0, 0}, {d1.x, d1.y, d1.z}}, source->layout().dims(),
                   DataType::UInt8, 1, means);
        EXPECT_EQ(level1[seed - 1], means);
    }
    EXPECT_NE(level1[0], level1[1]);
    bool built = false;
    ensure_pyramid(open_hdf5_source(path, "/v1"), path, [&](double) { built = true; });
    EXPECT_FALSE(built);
}

TEST(PyramidSource, TheCacheGoesBesideTheInputElseUnderTheUserCache) {
    const auto dir = testing::scratch_dir();
    const std::string input = write_input(dir / "in.nii", DataType::UInt8, 0, {40, 30, 20});
    EXPECT_EQ(pyramid_cache_xml(input), fs::absolute(input).string() + ".pyramid.xml");
    const fs::path cache = dir / "cache";
    const std::string a = pyramid_cache_xml_in(cache, (dir / "a" / "scan.nii").string());
    const std::string b = pyramid_cache_xml_in(cache, (dir / "b" / "scan.nii").string());
    EXPECT_NE(a, b);
    EXPECT_EQ(fs::path(a).parent_path(), cache);
    EXPECT_TRUE(fs::path(a).filename().string().starts_with("scan.nii-"));
    EXPECT_TRUE(a.ends_with(".pyramid.xml"));
    const char* old = std::getenv("XDG_CACHE_HOME");
    const std::string saved = old ? old : "";
    setenv("XDG_CACHE_HOME", cache.c_str(), 1);
    EXPECT_EQ(user_pyramid_cache_dir(input), cache / "volpaint" / "pyramids");
    if (::geteuid() != 0) {  // root writes into any folder
        const fs::path locked = dir / "locked";
        fs::create_directories(locked);
        const std::string in_locked =
            write_input(locked / "in.nii", DataType::UInt8, 0, {40, 30, 20});
        fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
        EXPECT_EQ(pyramid_cache_xml(in_locked),
                  pyramid_cache_xml_in(cache / "volpaint" / "pyramids", in_locked));
        fs::permissions(locked, fs::perms::owner_all);
    }
    if (old)
        setenv("XDG_CACHE_HOME", saved.c_str(), 1);
    else
        unsetenv("XDG_CACHE_HOME");
    // The identity names the size and time: a rewrite of other length changes it.
    const std::string id = input_identity(input);
    EXPECT_NE(id.find("size " + std::to_string(fs::file_size(input))), std::string::npos) << id;
    write_input(dir / "in.nii", DataType::UInt8, 0, {40, 30, 21});
    EXPECT_NE(input_identity(input), id);
}

// Two processes opening one input at once: one builds, the other waits and serves its cache.
TEST(PyramidSource, TwoProcessesAtOnceBuildItOnce) {
    const auto dir = testing::scratch_dir();
    const std::string input = write_input(dir / "in.nii", DataType::UInt16);
    const auto build = [&] {
        bool built = false;
        const auto pyramid = ensure_pyramid(opened(input), input, [&](double) { built = true; });
        return std::pair{built, read_level(*pyramid, 1)};
    };
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        int code = 3;
        try {
            code = build().first ? 1 : 0;
        } catch (...) {
        }
        std::_Exit(code);
    }
    const auto [built, level1] = build();
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    const int child_built = WEXITSTATUS(status);
    ASSERT_NE(child_built, 3) << "the child's build failed";
    EXPECT_NE(built, child_built == 1) << "built by " << (built ? "both" : "neither");
    EXPECT_EQ(level1, build().second);
}

TEST(PyramidSource, OpenedFromAPathItIsCachedWithItsLevels) {
    const auto dir = testing::scratch_dir();
    const std::string input = write_input(dir / "in.nii", DataType::Int16);
    const auto cached = open_pyramid_source(input);
    EXPECT_NE(dynamic_cast<const BrickCache*>(cached.get()), nullptr);
    EXPECT_EQ(cached->layout().levels.size(), pyramid_dims(cached->layout().dims()).size());
    const auto file = opened(input);
    EXPECT_EQ(read_level(*cached, 0), read_level(*file, 0));
    EXPECT_EQ(read_level(*cached, 2), read_level(*open_pyramid(file, input + ".pyramid.xml"), 2));
    // A .nii.gz held in memory gets no pyramid.
    write_input(dir / "in.nii.gz", DataType::Int16);
    EXPECT_EQ(open_pyramid_source((dir / "in.nii.gz").string())->layout().levels.size(), 1u);
}

TEST(PyramidSource, ASourceWithLevelsOrOfOneBrickIsServedAsItIs) {
    const auto dir = testing::scratch_dir();
    const std::string small = write_input(dir / "small.nii", DataType::UInt8, 0, {40, 30, 20});
    const auto file = opened(small);
    EXPECT_EQ(ensure_pyramid(file, small).get(), file.get());
    EXPECT_FALSE(fs::exists(small + ".pyramid.h5"));
}

}  // namespace
}  // namespace volpaint
