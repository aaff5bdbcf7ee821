// Writing BigDataViewer's XML + HDF5: what h5py reads of it (dims, resolutions, subdivisions,
// each level the 2x2x2 mean of the one below), reading it back, resuming a write cut off by a
// throw or a kill, refusals that leave nothing behind.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "common/base/volume_error.h"
#include "common/volume/bdv_writer.h"
#include "common/volume/hdf5_source.h"
#include "common/volume/pyramid.h"
#include "tests/hdf5_test_files.h"
#include "tests/scratch_dir.h"

namespace volpaint {
namespace {

namespace fs = std::filesystem;
using testing::Hdf5Files;

// Voxels made from their coordinates: a real source of any size and type, nothing held.
class PatternSource final : public VoxelSource {
  public:
    PatternSource(Dims dims, DataType type) {
        layout_.type = type;
        layout_.spacing = {0.5f, 0.75f, 1.25f};
        layout_.levels = {SourceLevel{.dims = dims}};
    }
    const SourceLayout& layout() const override { return layout_; }
    std::string name() const override { return "pattern"; }
    void read(int, const VoxelBox& box, std::span<std::byte> out) const override {
        const std::size_t e = element_bytes(layout_.type);
        std::size_t at = 0;
        for (std::int64_t z = box.lo[2]; z < box.hi[2]; ++z)
            for (std::int64_t y = box.lo[1]; y < box.hi[1]; ++y)
                for (std::int64_t x = box.lo[0]; x < box.hi[0]; ++x, at += e) {
                    const std::int64_t v = value(x, y, z);
                    if (e == 1)
                        out[at] = static_cast<std::byte>(v);
                    else {
                        const auto bits = static_cast<std::uint16_t>(v);
                        std::memcpy(out.data() + at, &bits, 2);
                    }
                }
    }
    std::int64_t value(std::int64_t x, std::int64_t y, std::int64_t z) const {
        const std::int64_t v = (x * 131 + y * 71 + z * 29 + (x * y) % 97) % 65536;
        if (layout_.type == DataType::Int16) return v - 32768;
        if (layout_.type == DataType::UInt8 || layout_.type == DataType::Int8) return v % 256;
        return v;
    }

  private:
    SourceLayout layout_;
};

std::vector<std::byte> read_all(const VoxelSource& source, int level) {
    const Dims d = source.layout().levels[static_cast<std::size_t>(level)].dims;
    std::vector<std::byte> out(static_cast<std::size_t>(d.count()) * voxel_bytes(source.layout()));
    source.read(level, {{0, 0, 0}, {d.x, d.y, d.z}}, out);
    return out;
}

void write_raw(const fs::path& path, const std::vector<std::byte>& bytes) {
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
}

struct Stop : std::runtime_error {
    Stop() : std::runtime_error("stopped") {}
};

// The first fraction a write reports: 0 < it <= one chunk's share when it starts afresh.
double first_fraction(const VoxelSource& source, const std::string& xml) {
    double first = -1;
    write_bdv(source, xml, [&](double f) {
        if (first < 0) first = f;
    });
    return first;
}

class BdvWriter : public ::testing::Test {
  protected:
    void SetUp() override {
        if (!Hdf5Files::reason_missing().empty()) GTEST_SKIP() << Hdf5Files::reason_missing();
        dir_ = volpaint::testing::scratch_dir();
    }
    static void TearDownTestSuite() { Hdf5Files::remove(); }
    fs::path dir_;
    const PatternSource source_{{150, 97, 71}, DataType::UInt16};  // odd edges; 3 levels
};

TEST_F(BdvWriter, WritesAPyramidH5pyFindsWellMadeAndReadsItBack) {
    const std::string xml = (dir_ / "pattern.xml").string();
    std::vector<double> fractions;
    write_bdv(source_, xml, [&](double f) { fractions.push_back(f); });
    EXPECT_TRUE(fs::exists(dir_ / "pattern.h5"));
    EXPECT_FALSE(fs::exists(dir_ / "pattern.h5.partial"));
    ASSERT_FALSE(fractions.empty());
    EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
    EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));

    const auto level0 = read_all(source_, 0);
    write_raw(dir_ / "reference.raw", level0);
    const auto [ok, text] = Hdf5Files::check_bdv(xml, (dir_ / "reference.raw").string());
    EXPECT_TRUE(ok) << text;
    EXPECT_NE(text.find("ok 3 levels"), std::string::npos) << text;

    const auto back = open_hdf5_source(xml);
    const SourceLayout& layout = back->layout();
    EXPECT_EQ(layout.type, DataType::UInt16);
    EXPECT_FLOAT_EQ(layout.spacing.y, 0.75f);
    ASSERT_EQ(layout.levels.size(), 3u);
    EXPECT_EQ(layout.levels[2].dims, (Dims{38, 25, 18}));
    EXPECT_EQ(layout.levels[1].factor, (std::array<int, 3>{2, 2, 2}));
    EXPECT_EQ(layout.levels[1].chunk, (std::array<int, 3>{64, 49, 36}));
    EXPECT_EQ(read_all(*back, 0), level0);
    std::vector<std::byte> mean(static_cast<std::size_t>(layout.levels[1].dims.count()) * 2);
    downsample_from(source_, 0, {{0, 0, 0}, {75, 49, 36}}, mean);
    EXPECT_EQ(read_all(*back, 1), mean);
}

TEST_F(BdvWriter, SignedVoxelsAreShiftedIntoUint16AndReadBackAsTheSameValues) {
    const PatternSource signed_source({40, 30, 20}, DataType::Int16);
    const std::string xml = (dir_ / "signed.xml").string();
    write_bdv(signed_source, xml);
    const auto back = open_hdf5_source(xml);
    const auto stored = read_all(*back, 0);
    const ValueMap map = back->layout().map;
    int wrong = 0;
    for (std::int64_t z = 0, i = 0; z < 20; ++z)
        for (std::int64_t y = 0; y < 30; ++y)
            for (std::int64_t x = 0; x < 40; ++x, ++i) {
                std::uint16_t u;
                std::memcpy(&u, stored.data() + i * 2, 2);
                wrong += map.value(u) != static_cast<float>(signed_source.value(x, y, z));
            }
    EXPECT_EQ(wrong, 0);
    EXPECT_TRUE(Hdf5Files::check_bdv(xml).first);
}

// Stopped by its progress callback, the write leaves only its partial file; the next run
// continues from the chunks it finished and ends with the bytes of one uninterrupted run.
TEST_F(BdvWriter, AWriteStoppedByItsCallbackResumesToTheSameBytes) {
    fs::create_directories(dir_ / "whole");
    fs::create_directories(dir_ / "resumed");
    write_bdv(source_, (dir_ / "whole/v.xml").string());
    const std::string xml = (dir_ / "resumed/v.xml").string();
    EXPECT_THROW(write_bdv(source_, xml,
                           [](double f) {
                               if (f > 0.4) throw Stop();
                           }),
                 Stop);
    EXPECT_FALSE(fs::exists(xml));
    EXPECT_FALSE(fs::exists(dir_ / "resumed/v.h5"));
    EXPECT_TRUE(fs::exists(dir_ / "resumed/v.h5.partial"));
    EXPECT_GT(first_fraction(source_, xml), 0.4) << "started over instead of continuing";
    EXPECT_EQ(Hdf5Files::bytes(dir_ / "resumed/v.h5"), Hdf5Files::bytes(dir_ / "whole/v.h5"));
    EXPECT_EQ(Hdf5Files::bytes(xml), Hdf5Files::bytes(dir_ / "whole/v.xml"));
}

// Killed outright (no destructor, no close: HDF5's caches die with the process), the partial
// file still opens and the next run finishes it.
TEST_F(BdvWriter, AWriteKilledMidwayResumesToTheSameBytes) {
    fs::create_directories(dir_ / "whole");
    fs::create_directories(dir_ / "killed");
    write_bdv(source_, (dir_ / "whole/v.xml").string());
    const std::string xml = (dir_ / "killed/v.xml").string();
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        write_bdv(source_, xml, [](double f) {
            if (f > 0.55) raise(SIGKILL);
        });
        _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    EXPECT_FALSE(fs::exists(xml));
    ASSERT_TRUE(fs::exists(dir_ / "killed/v.h5.partial"));
    EXPECT_GT(first_fraction(source_, xml), 0.5) << "started over instead of continuing";
    EXPECT_EQ(Hdf5Files::bytes(dir_ / "killed/v.h5"), Hdf5Files::bytes(dir_ / "whole/v.h5"));
}

TEST_F(BdvWriter, AnotherSourceStartsThePartialFileOver) {
    const std::string xml = (dir_ / "v.xml").string();
    EXPECT_THROW(write_bdv(source_, xml,
                           [](double f) {
                               if (f > 0.3) throw Stop();
                           }),
                 Stop);
    const PatternSource other({256, 256, 16}, DataType::UInt8);  // 16 chunks
    EXPECT_LT(first_fraction(other, xml), 0.3);
    EXPECT_EQ(open_hdf5_source(xml)->layout().dims(), (Dims{256, 256, 16}));
}

TEST_F(BdvWriter, TypesBigDataViewerCannotHoldAreRefusedLeavingNothing) {
    const PatternSource floats({10, 10, 10}, DataType::Float32);
    const std::string xml = (dir_ / "f.xml").string();
    try {
        write_bdv(floats, xml);
        ADD_FAILURE() << "a float32 source was written";
    } catch (const VolumeError& e) {
        EXPECT_NE(std::string(e.what()).find("f.xml"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("float32"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace volpaint
