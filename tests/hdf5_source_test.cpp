// HDF5 volumes as h5py writes them (tests/data/write_hdf5_volumes.py: plain, ilastik-style,
// BigDataViewer, broken), read back voxel for voxel, level by level, box by box.
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include <gtest/gtest.h>

#include "common/base/volume_error.h"
#include "common/volume/hdf5_source.h"
#include "tests/hdf5_test_files.h"

namespace volpaint {
namespace {

namespace fs = std::filesystem;
using testing::Hdf5Files;

// The bytes of `box` cut from a whole level held in the VoxelSource order.
std::vector<std::byte> cut(const std::vector<std::byte>& level, const Dims& dims,
                           const VoxelBox& box, std::size_t voxel) {
    std::vector<std::byte> out;
    for (std::int64_t z = box.lo[2]; z < box.hi[2]; ++z)
        for (std::int64_t y = box.lo[1]; y < box.hi[1]; ++y) {
            const auto row = static_cast<std::size_t>((z * dims.y + y) * dims.x + box.lo[0]);
            const auto* first = level.data() + row * voxel;
            out.insert(out.end(), first, first + (box.hi[0] - box.lo[0]) * voxel);
        }
    return out;
}

VoxelBox whole(const Dims& d) {
    return {{0, 0, 0}, {d.x, d.y, d.z}};
}

std::vector<std::byte> read_box(const VoxelSource& source, int level, const VoxelBox& box) {
    std::vector<std::byte> out(static_cast<std::size_t>(box.count()) *
                               voxel_bytes(source.layout()));
    source.read(level, box, out);
    return out;
}

// Boxes that cut across the file's chunks, at the level's edges too.
std::vector<VoxelBox> odd_boxes(const Dims& d, unsigned seed) {
    std::mt19937 random(seed);
    std::vector<VoxelBox> boxes{{{d.x - 1, d.y - 1, d.z - 1}, {d.x, d.y, d.z}}};
    const std::int64_t size[3] = {d.x, d.y, d.z};
    for (int i = 0; i < 6; ++i) {
        VoxelBox b;
        for (int a = 0; a < 3; ++a) {
            b.lo[a] = std::uniform_int_distribution<std::int64_t>(0, size[a] - 1)(random);
            b.hi[a] = std::uniform_int_distribution<std::int64_t>(b.lo[a] + 1, size[a])(random);
        }
        boxes.push_back(b);
    }
    return boxes;
}

std::string open_error(const fs::path& path, const std::string& dataset = "") {
    try {
        const auto source = open_hdf5_source(path.string(), dataset);
        read_box(*source, 0, whole(source->layout().dims()));
    } catch (const VolumeError& e) {
        return e.what();
    }
    return "";
}

class Hdf5Source : public ::testing::Test {
  protected:
    void SetUp() override {
        if (!Hdf5Files::reason_missing().empty()) GTEST_SKIP() << Hdf5Files::reason_missing();
    }
    static void TearDownTestSuite() { Hdf5Files::remove(); }
    static fs::path dir() { return Hdf5Files::dir(); }
};

TEST_F(Hdf5Source, ReadsEveryVolumeTheReferenceToolWroteVoxelForVoxel) {
    const nlohmann::json index = Hdf5Files::index();
    ASSERT_GE(index.size(), 9u);
    for (const auto& [name, entry] : index.items()) {
        SCOPED_TRACE(name);
        const auto source = open_hdf5_source((dir() / entry["file"].get<std::string>()).string(),
                                             entry.value("dataset", std::string()));
        const SourceLayout& layout = source->layout();
        EXPECT_EQ(to_string(layout.type), entry["type"].get<std::string>());
        EXPECT_EQ(layout.channels, entry["channels"].get<int>());
        if (entry.contains("spacing")) {
            EXPECT_FLOAT_EQ(layout.spacing.x, entry["spacing"][0].get<float>());
            EXPECT_FLOAT_EQ(layout.spacing.z, entry["spacing"][2].get<float>());
        }
        ASSERT_EQ(layout.levels.size(), entry["levels"].size());
        for (std::size_t k = 0; k < layout.levels.size(); ++k) {
            const auto& expected = entry["levels"][k];
            const SourceLevel& level = layout.levels[k];
            const Dims dims{expected["dims"][0], expected["dims"][1], expected["dims"][2]};
            ASSERT_EQ(level.dims, dims) << "level " << k;
            if (expected.contains("factor")) {
                EXPECT_EQ(level.factor[2], expected["factor"][2].get<int>());
            }
            if (expected.contains("chunk")) {
                EXPECT_EQ(level.chunk,
                          (std::array<int, 3>{expected["chunk"][0], expected["chunk"][1],
                                              expected["chunk"][2]}));
            }
            const auto reference = Hdf5Files::bytes(dir() / expected["raw"].get<std::string>());
            const int l = static_cast<int>(k);
            ASSERT_EQ(read_box(*source, l, whole(dims)), reference) << "level " << k;
            for (const VoxelBox& box : odd_boxes(dims, static_cast<unsigned>(k)))
                ASSERT_EQ(read_box(*source, l, box), cut(reference, dims, box, voxel_bytes(layout)))
                    << "level " << k;
        }
    }
}

TEST_F(Hdf5Source, BigDataViewerKeepsUint16InInt16DatasetsAndItsXmlsVoxelSize) {
    const auto source = open_hdf5_source((dir() / "bdv.xml").string());
    EXPECT_EQ(source->layout().type, DataType::UInt16);
    EXPECT_FLOAT_EQ(source->layout().spacing.z, 2.0f);
    EXPECT_EQ(source->layout().levels[1].dims, (Dims{25, 18, 10}));  // floor(50/2, 37/2, 20/2)
    // Half the reference's voxels are above 32767: read as int16 converted, they would be clamped.
    const auto level0 = read_box(*source, 0, whole(source->layout().dims()));
    int above = 0;
    for (std::size_t i = 0; i < level0.size(); i += 2) {
        std::uint16_t v;
        std::memcpy(&v, level0.data() + i, 2);
        above += v > 32767;
    }
    EXPECT_GT(above, static_cast<int>(level0.size() / 2 / 3));
    // Its .h5 alone reads as the same pyramid, without the XML's voxel size.
    const auto bare = open_hdf5_source((dir() / "bdv.h5").string());
    EXPECT_EQ(bare->layout().levels.size(), 3u);
    EXPECT_EQ(read_box(*bare, 0, whole(bare->layout().dims())), level0);
}

TEST_F(Hdf5Source, SeveralDatasetsAreListedUntilOneIsChosen) {
    const std::string error = open_error(dir() / "several.h5");
    EXPECT_NE(error.find("several.h5"), std::string::npos) << error;
    EXPECT_NE(error.find("--dataset"), std::string::npos) << error;
    EXPECT_NE(error.find("/raw (4x5x6, 8-bit unsigned integer)"), std::string::npos) << error;
    EXPECT_NE(error.find("/labels/seg"), std::string::npos) << error;
    EXPECT_EQ(error.find("/meta"), std::string::npos) << "a 1-D table is no volume: " << error;
    EXPECT_EQ(open_error(dir() / "several.h5", "raw"), "");
    const std::string missing = open_error(dir() / "several.h5", "/nothing");
    EXPECT_NE(missing.find("no dataset /nothing"), std::string::npos) << missing;
}

// HDF5 reads a chunk never written as the dataset's fill value, and so do h5py and
// BigDataViewer: a sparse dataset is legal HDF5 (ilastik writes them), so volpaint reads it too.
TEST_F(Hdf5Source, UnwrittenChunksReadAsTheFillValue) {
    const auto source = open_hdf5_source((dir() / "sparse.h5").string());
    const auto written = read_box(*source, 0, {{0, 0, 0}, {1, 1, 1}});
    const auto unwritten = read_box(*source, 0, {{15, 15, 15}, {16, 16, 16}});
    std::uint16_t a = 0, b = 0;
    std::memcpy(&a, written.data(), 2);
    std::memcpy(&b, unwritten.data(), 2);
    EXPECT_EQ(a, 1000);
    EXPECT_EQ(b, 7);
}

TEST_F(Hdf5Source, BrokenFilesAreRefusedNamingFileDatasetAndReason) {
    const std::string truncated = open_error(dir() / "truncated.h5");
    EXPECT_NE(truncated.find("truncated.h5"), std::string::npos) << truncated;
    EXPECT_NE(truncated.find("truncated file"), std::string::npos) << truncated;
    const std::string text = open_error(dir() / "not_hdf5.h5");
    EXPECT_NE(text.find("not an HDF5 file"), std::string::npos) << text;
    const std::string levels = open_error(dir() / "bad_levels.xml");
    EXPECT_NE(levels.find("bad_levels.h5:/t00000/s00/1/cells"), std::string::npos) << levels;
    EXPECT_NE(levels.find("resolutions"), std::string::npos) << levels;
    EXPECT_NE(open_error(dir() / "missing.h5").find("no such file"), std::string::npos);
    const std::string flat = open_error(dir() / "bdv_flat.h5");
    EXPECT_NE(flat.find("bdv_flat.h5:/t00000/s00/0/cells: is 8x8, not 3-D"), std::string::npos)
        << flat;
    for (const auto& [file, type] :
         {std::pair{"complex.h5", "compound"}, std::pair{"int64.h5", "64-bit signed integer"},
          std::pair{"strings.h5", "string"}}) {
        const std::string error = open_error(dir() / file);
        EXPECT_NE(error.find(std::string(file) + ":/volume"), std::string::npos) << error;
        EXPECT_NE(error.find(type), std::string::npos) << error;
    }
}

// The programs that hold a whole volume read these files through load_volume: the values of
// level 0, the BigDataViewer voxel size, --dataset's choice.
TEST_F(Hdf5Source, LoadVolumeReadsLevelZeroAsValues) {
    const auto source = open_hdf5_source((dir() / "bdv.xml").string());
    const Volume volume = load_volume((dir() / "bdv.xml").string());
    ASSERT_EQ(volume.dims(), source->layout().dims());
    EXPECT_FLOAT_EQ(volume.spacing().z, 2.0f);
    EXPECT_EQ(volume.source.datatype, DataType::UInt16);
    const auto stored = read_box(*source, 0, whole(volume.dims()));
    std::int64_t wrong = 0;
    for (std::size_t i = 0; i < volume.value_count(); ++i) {
        std::uint16_t u;
        std::memcpy(&u, stored.data() + i * 2, 2);
        wrong += volume.value(i) != static_cast<float>(u);
    }
    EXPECT_EQ(wrong, 0);
    const Volume chosen =
        load_volume((dir() / "several.h5").string(), LoadOptions{.dataset = "/labels/seg"});
    EXPECT_EQ(chosen.dims(), (Dims{6, 5, 4}));
    LoadOptions small;
    small.max_bytes = 1000;
    try {
        load_volume((dir() / "plain.h5").string(), small);
        ADD_FAILURE() << "a volume past the memory limit was loaded";
    } catch (const VolumeError& e) {
        EXPECT_NE(std::string(e.what()).find("plain.h5:/volume"), std::string::npos) << e.what();
    }
}

// HDF5's serial build is not thread-safe: the adapter serialises, so reads from many threads
// at once give the voxels one thread reads.
TEST_F(Hdf5Source, ReadsFromSeveralThreadsAtOnceAgree) {
    const auto source = open_hdf5_source((dir() / "ilastik_zyxc.h5").string());
    const Dims d = source->layout().dims();
    const auto reference = read_box(*source, 0, whole(d));
    std::vector<std::thread> threads;
    std::vector<int> wrong(8, 0);
    for (int t = 0; t < 8; ++t)
        threads.emplace_back([&, t] {
            for (int i = 0; i < 20; ++i)
                for (const VoxelBox& box : odd_boxes(d, static_cast<unsigned>(t * 100 + i)))
                    wrong[static_cast<std::size_t>(t)] +=
                        read_box(*source, 0, box) != cut(reference, d, box, 1);
        });
    for (auto& t : threads) t.join();
    for (int t = 0; t < 8; ++t) EXPECT_EQ(wrong[static_cast<std::size_t>(t)], 0) << "thread " << t;
}

}  // namespace
}  // namespace volpaint
