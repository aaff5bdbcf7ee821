// volpaint-trainer --convert-to-bdv: a .nii.gz (read whole) and an HDF5 file (read box by box)
// become BigDataViewer pyramids h5py finds well made, holding the voxels volpaint loads.
#include <cstring>
#include <filesystem>

#include <gtest/gtest.h>

#include "common/volume/hdf5_source.h"
#include "tests/binary_run.h"
#include "tests/hdf5_test_files.h"
#include "tests/scratch_dir.h"
#include "trainer/batch/convert_to_bdv.h"

namespace volpaint {
namespace {

namespace fs = std::filesystem;
using testing::Hdf5Files;

const char* const kColin27 = "/usr/share/mricron/templates/ch2.nii.gz";

class ConvertToBdv : public ::testing::Test {
  protected:
    static void TearDownTestSuite() { Hdf5Files::remove(); }
};

TEST_F(ConvertToBdv, TheOutputGoesBesideTheInputWithoutItsExtensions) {
    EXPECT_EQ(default_bdv_output("/data/head.nii.gz"), "/data/head.xml");
    EXPECT_EQ(default_bdv_output("scan.ome.h5"), "scan.ome.xml");
    EXPECT_EQ(default_bdv_output("pyramid.xml"), "pyramid-bdv.xml");
}

TEST_F(ConvertToBdv, Colin27BecomesAPyramidOfItsOwnVoxels) {
    if (!fs::exists(kColin27)) GTEST_SKIP() << "mricron-data (Colin27) is not installed";
    if (!Hdf5Files::reason_missing().empty()) GTEST_SKIP() << Hdf5Files::reason_missing();
    const fs::path dir = volpaint::testing::scratch_dir();
    const std::string xml = (dir / "colin.xml").string();
    const auto run = volpaint::testing::run_binary(
        "volpaint-trainer", std::string("--convert-to-bdv ") + kColin27 + " --output " + xml);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(run.output.find("wrote " + xml), std::string::npos) << run.output;
    const auto [ok, text] = Hdf5Files::check_bdv(xml);
    EXPECT_TRUE(ok) << text;
    const Volume volume = load_volume(kColin27);
    const auto source = open_hdf5_source(xml);
    ASSERT_EQ(source->layout().dims(), volume.dims());
    EXPECT_FLOAT_EQ(source->layout().spacing.x, volume.spacing().x);
    const Dims d = volume.dims();
    std::vector<std::byte> stored(static_cast<std::size_t>(d.count()) * 2);
    source->read(0, {{0, 0, 0}, {d.x, d.y, d.z}}, stored);
    std::int64_t wrong = 0;
    for (std::size_t i = 0; i < volume.value_count(); ++i) {
        std::uint16_t u;
        std::memcpy(&u, stored.data() + i * 2, 2);
        wrong += source->layout().map.value(u) != volume.value(i);
    }
    EXPECT_EQ(wrong, 0);
}

TEST_F(ConvertToBdv, AnHdf5InputItCannotReadIsRefusedLeavingNothing) {
    if (!Hdf5Files::reason_missing().empty()) GTEST_SKIP() << Hdf5Files::reason_missing();
    const fs::path dir = volpaint::testing::scratch_dir();
    const std::string xml = (dir / "out.xml").string();
    const std::string bad = (Hdf5Files::dir() / "int64.h5").string();
    const auto run = volpaint::testing::run_binary("volpaint-trainer",
                                                   "--convert-to-bdv " + bad + " --output " + xml);
    EXPECT_EQ(run.exit_code, 1) << run.output;
    EXPECT_NE(run.output.find("int64.h5:/volume"), std::string::npos) << run.output;
    EXPECT_TRUE(fs::is_empty(dir));
    const std::string several = (Hdf5Files::dir() / "several.h5").string();
    const auto chosen = volpaint::testing::run_binary(
        "volpaint-trainer", "--convert-to-bdv " + several + " --dataset /raw --output " + xml);
    EXPECT_EQ(chosen.exit_code, 0) << chosen.output;
    EXPECT_TRUE(Hdf5Files::check_bdv(xml).first);
}

}  // namespace
}  // namespace volpaint
