// DICOM inputs as a user meets them: files on which GDCM fails an assertion come back as a
// refusal naming the file while this process carries on (common/volume/child_read.h); 1-bit
// pixels are refused as such; the 12-bit JPEGs among pydicom's test files load to what DCMTK
// decodes; a file's window preset is what the slices open with. The files are pydicom's own
// (Debian's python3-pydicom) and tests/data/write_odd_dicoms.py's.
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "common/base/volume_error.h"
#include "common/volume/child_read.h"
#include "common/volume/display_window.h"
#include "common/volume/volume_io.h"
#include "tests/scratch_dir.h"
#include "tests/volume_load_error.h"
#include "tests/volume_values.h"
#include "trainer/engine/engine.h"

namespace volpaint {
namespace {

namespace fs = std::filesystem;

const fs::path kPydicomFiles = "/usr/lib/python3/dist-packages/pydicom/data/test_files";
const char* const kDebianPython = "/usr/bin/python3";

std::string load_error(const fs::path& path) {
    return testing::volume_load_error(path.string());
}

class PydicomFiles : public ::testing::Test {
  protected:
    void SetUp() override {
        if (!fs::exists(kPydicomFiles / "CT_small.dcm"))
            GTEST_SKIP() << "python3-pydicom's test files are not installed";
    }
};

TEST_F(PydicomFiles, RtDoseWithoutFrameCountIsRefusedAndThisProcessGoesOn) {
    for (const char* name :
         {"rtdose_1frame.dcm", "rtdose_expb_1frame.dcm", "rtdose_rle_1frame.dcm"}) {
        const std::string error = load_error(kPydicomFiles / name);
        EXPECT_NE(error.find(std::string(name) + ": unsupported DICOM: an RT Dose without "
                                                 "NumberOfFrames"),
                  std::string::npos)
            << error;
    }
    const Volume dose = load_volume((kPydicomFiles / "rtdose.dcm").string());  // 15 frames
    EXPECT_EQ(dose.dims(), (Dims{10, 10, 15}));
}

TEST_F(PydicomFiles, OneBitPixelsAreRefusedAsOneBit) {
    const std::string error = load_error(kPydicomFiles / "liver_1frame.dcm");
    EXPECT_NE(error.find("liver_1frame.dcm: unsupported DICOM: 1-bit pixels"), std::string::npos)
        << error;
    EXPECT_EQ(error.find("truncated"), std::string::npos) << error;
}

TEST_F(PydicomFiles, ObjectsWithoutPixelsAreRefusedAsNotImages) {
    for (const char* name : {"rtplan.dcm", "rtstruct.dcm", "test-SR.dcm"}) {
        const std::string error = load_error(kPydicomFiles / name);
        EXPECT_NE(error.find(std::string(name) + ": unsupported DICOM: no pixel data"),
                  std::string::npos)
            << error;
    }
}

// An implicit-VR data set under a meta header that names an explicit syntax: the meta-header walk
// once called it truncated; GDCM reads it only after seconds of misreading it as explicit VR.
TEST_F(PydicomFiles, ImplicitDataSetUnderAnExplicitSyntaxIsRefusedAsSuch) {
    const std::string error = load_error(kPydicomFiles / "SC_rgb_jpeg.dcm");
    EXPECT_NE(error.find("SC_rgb_jpeg.dcm: unsupported DICOM: its data set is implicit VR"),
              std::string::npos)
        << error;
}

// libjpeg (8-bit) prints "Unsupported JPEG data precision 12" and GDCM decodes with its 12-bit
// codec: every voxel must be DCMTK's, an independent decoder.
TEST_F(PydicomFiles, TwelveBitJpegsLoadToDcmtksPixels) {
    if (std::system("command -v dcmdjpeg >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "dcmdjpeg (dcmtk) is not installed";
    const fs::path dir = testing::scratch_dir();
    ASSERT_EQ(
        std::system((std::string(kDebianPython) +
                     " " VOLPAINT_SOURCE_DIR "/tests/data/write_odd_dicoms.py " + dir.string())
                        .c_str()),
        0);
    for (const char* stem : {"JPEG-lossy", "JPGExtended"}) {
        const Volume v = load_volume((kPydicomFiles / (std::string(stem) + ".dcm")).string(),
                                     {.keep_file_axes = true});
        ASSERT_EQ(v.dims(), (Dims{256, 1024, 1})) << stem;
        std::ifstream in(dir / (std::string(stem) + ".u16"), std::ios::binary);
        std::vector<std::uint16_t> want(256 * 1024);
        in.read(reinterpret_cast<char*>(want.data()), std::streamsize(want.size() * 2));
        ASSERT_TRUE(in) << stem << ": no DCMTK reference";
        std::size_t differ = 0;
        const std::vector<float> got = test::values_of(v);
        for (std::size_t i = 0; i < want.size(); ++i) differ += got[i] != float(want[i]);
        EXPECT_EQ(differ, 0u) << stem << ": voxels differ from DCMTK's";
        EXPECT_EQ(v.at(140, 420, 0), 244.0f) << stem;  // pydicom's GDCM test values
        EXPECT_EQ(v.at(120, 230, 0), 95.0f) << stem;
    }
}

class OddDicoms : public ::testing::Test {
  protected:
    void SetUp() override {
        if (std::system(
                (std::string(kDebianPython) + " -c 'import pydicom, numpy' 2>/dev/null").c_str()) !=
            0)
            GTEST_SKIP() << "Debian's python3 with pydicom is not installed";
        dir_ = testing::scratch_dir();
        ASSERT_EQ(
            std::system((std::string(kDebianPython) +
                         " " VOLPAINT_SOURCE_DIR "/tests/data/write_odd_dicoms.py " + dir_.string())
                            .c_str()),
            0);
    }
    fs::path dir_;
};

TEST_F(OddDicoms, TheFilesWindowPresetIsWhatTheSlicesOpenWith) {
    const auto volume = std::make_shared<Volume>(load_volume((dir_ / "single_slice.dcm").string()));
    EXPECT_EQ(volume->source.window_center, 40.0f);  // the first of the presets
    EXPECT_EQ(volume->source.window_width, 400.0f);
    EXPECT_EQ(volume->value_range().first, -1024.0f);  // the same units: rescaled
    const DisplayWindow w = initial_window(*volume);
    EXPECT_EQ(w.lo, -160.0f);
    EXPECT_EQ(w.hi, 240.0f);
    const Engine engine(volume, FeatureSpec::paper_scalar(), TrainingOptions{});
    EXPECT_EQ(engine.display_range(), (std::pair{-160.0f, 240.0f}));

    const Volume plain = load_volume((dir_ / "no_window.dcm").string());
    EXPECT_EQ(plain.source.window_width, 0.0f);
    const DisplayWindow automatic = initial_window(plain);
    EXPECT_EQ(automatic.lo, auto_window(plain).lo);
    EXPECT_EQ(automatic.hi, auto_window(plain).hi);
    EXPECT_NE(automatic.lo, -160.0f);
}

TEST_F(OddDicoms, ASingleSliceLoadsAsOneSlice) {
    const Volume v = load_volume((dir_ / "single_slice.dcm").string(), {.keep_file_axes = true});
    EXPECT_EQ(v.dims(), (Dims{64, 48, 1}));
    EXPECT_EQ(v.at(10, 2, 0), -1024.0f + 10 * 30 + 2 * 5);
}

TEST(ChildRead, TheVolumeComesBackWhole) {
    Volume made(Dims{5, 4, 3}, 3, Spacing{0.5f, 0.25f, 2});
    for (std::size_t i = 0; i < made.floats().size(); ++i) made.floats()[i] = float(i) * 0.5f - 7;
    made.orientation.sform_code = 1;
    made.orientation.srow[0] = {0.5f, 0, 0, -12};
    made.source = {.path = "made.dcm",
                   .datatype = DataType::RGB24,
                   .original_min = -7,
                   .original_max = 83.5f,
                   .nonfinite_count = 2,
                   .window_center = 3,
                   .window_width = 9};
    const Volume back = read_in_child(
        "made.dcm", [&] { return made; }, "died");
    EXPECT_EQ(back.dims(), made.dims());
    EXPECT_EQ(back.channels(), 3);
    EXPECT_EQ(back.spacing(), made.spacing());
    EXPECT_TRUE(test::values_of(back) == test::values_of(made));
    EXPECT_EQ(back.orientation.srow, made.orientation.srow);
    EXPECT_EQ(back.orientation.sform_code, 1);
    EXPECT_EQ(back.source.path, "made.dcm");
    EXPECT_EQ(back.source.datatype, DataType::RGB24);
    EXPECT_EQ(back.source.original_max, 83.5f);
    EXPECT_EQ(back.source.nonfinite_count, 2);
    EXPECT_EQ(back.source.window_center, 3.0f);
    EXPECT_EQ(back.source.window_width, 9.0f);
}

TEST(ChildRead, ARefusalKeepsItsFileAndReason) {
    try {
        read_in_child(
            "series",
            []() -> Volume { throw VolumeError("series/slice7.dcm", "truncated: short"); }, "died");
        ADD_FAILURE() << "no error";
    } catch (const VolumeError& e) {
        EXPECT_EQ(e.path(), "series/slice7.dcm");
        EXPECT_STREQ(e.what(), "series/slice7.dcm: truncated: short");
    }
}

TEST(ChildRead, AnAbortEndsTheChildNotThisProcess) {
    const pid_t self = ::getpid();
    try {
        read_in_child(
            "bad.dcm", []() -> Volume { std::abort(); }, "unsupported DICOM: the reader stopped");
        ADD_FAILURE() << "no error";
    } catch (const VolumeError& e) {
        EXPECT_STREQ(e.what(), "bad.dcm: unsupported DICOM: the reader stopped (Aborted)");
    }
    EXPECT_EQ(::getpid(), self);
}

}  // namespace
}  // namespace volpaint
