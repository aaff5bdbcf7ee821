// The formats read through ITK (common/volume/itk_reader.h): Colin27 written as an oblique DICOM
// series, NRRD and MetaImage (tests/data/write_colin27_formats.py, at test time, into the build's
// scratch folder) must load to the NIfTI original's voxels and world geometry, and the DICOM series
// to what dcm2niix, an outside referee, makes of it.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "common/base/volume_error.h"
#include "common/volume/orientation.h"
#include "common/volume/volume_io.h"
#include "tests/scratch_dir.h"
#include "tests/volume_load_error.h"
#include "tests/volume_values.h"

namespace volpaint {
namespace {

namespace fs = std::filesystem;

const char* const kColin27 = "/usr/share/mricron/templates/ch2.nii.gz";
// Debian's interpreter: it holds nibabel and pydicom, which a python3 earlier on PATH may lack.
const char* const kDebianPython = "/usr/bin/python3";
// World positions must agree to a tenth of a micrometre.
constexpr double kWorldToleranceMm = 1e-4;
// dcm2niix derives the slice step from ImagePositionPatient in float32: its matrix puts Colin27's
// far corner 0.87 micrometres from the exact one, so the referee is held to one micrometre.
constexpr double kRefereeToleranceMm = 1e-3;

bool command_succeeds(const std::string& command) {
    return std::system((command + " >/dev/null 2>&1").c_str()) == 0;
}

// Why the generated files cannot be made here, or "" when they can.
std::string missing_tool() {
    if (!fs::exists(kColin27)) return "mricron-data (Colin27) is not installed";
    if (!command_succeeds(std::string(kDebianPython) + " -c 'import nibabel, pydicom, numpy'"))
        return "Debian's python3 with nibabel and pydicom is not installed";
    return "";
}

// The files are written once per run of the test binary, as every test here reads them, into a
// folder of that process's own: ctest runs each test as a process, two at a time.
class ItkFormats : public ::testing::Test {
  protected:
    static fs::path data_dir() {
        return fs::path(VOLPAINT_SCRATCH_DIR) / ("itk_formats_" + std::to_string(::getpid()));
    }
    static void TearDownTestSuite() { fs::remove_all(data_dir()); }

    // dcm2niix's NIfTI of the DICOM series in data_dir()/series; "" when dcm2niix is missing.
    static std::string dcm2niix_of(const std::string& series) {
        if (!command_succeeds("command -v dcm2niix")) return "";
        const fs::path out = data_dir() / ("dcm2niix_" + series);
        fs::create_directories(out);
        EXPECT_TRUE(command_succeeds("dcm2niix -o " + out.string() + " -f colin " +
                                     (data_dir() / series).string()));
        return (out / "colin.nii").string();
    }

    static void SetUpTestSuite() {
        skip_reason_ = missing_tool();
        if (!skip_reason_.empty()) return;
        fs::remove_all(data_dir());
        const std::string command = std::string(kDebianPython) +
                                    " " VOLPAINT_SOURCE_DIR
                                    "/tests/data/write_colin27_formats.py " +
                                    kColin27 + " " + data_dir().string();
        written_ = command_succeeds(command);
    }

    void SetUp() override {
        if (!skip_reason_.empty()) GTEST_SKIP() << skip_reason_;
        ASSERT_TRUE(written_) << "tests/data/write_colin27_formats.py failed";
    }

    static inline std::string skip_reason_;
    static inline bool written_ = false;
};

// The largest distance between where two matrices put the corners of a dims-sized grid.
double corner_distance(const Affine& a, const Affine& b, const Dims& d) {
    double worst = 0;
    for (int corner = 0; corner < 8; ++corner) {
        const std::array<double, 3> ijk = {corner & 1 ? double(d.x - 1) : 0.0,
                                           corner & 2 ? double(d.y - 1) : 0.0,
                                           corner & 4 ? double(d.z - 1) : 0.0};
        double squared = 0;
        for (int row = 0; row < 3; ++row) {
            double delta = a[row][3] - b[row][3];
            for (int col = 0; col < 3; ++col) delta += (a[row][col] - b[row][col]) * ijk[col];
            squared += delta * delta;
        }
        worst = std::max(worst, std::sqrt(squared));
    }
    return worst;
}

Affine world_of(const Volume& v) {
    return voxel_to_world(v.orientation, v.spacing());
}

void expect_same_volume(const Volume& got, const Volume& want, const std::string& what) {
    ASSERT_EQ(got.dims(), want.dims()) << what;
    ASSERT_EQ(got.channels(), want.channels()) << what;
    EXPECT_TRUE(test::values_of(got) == test::values_of(want)) << what << ": voxels differ";
    EXPECT_LT(corner_distance(world_of(got), world_of(want), got.dims()), kWorldToleranceMm)
        << what << ": voxel-to-world differs";
    for (int axis = 0; axis < 3; ++axis)
        EXPECT_NEAR((&got.spacing().x)[axis], (&want.spacing().x)[axis], 1e-5) << what;
}

std::string load_error(const fs::path& path) {
    return testing::volume_load_error(path.string());
}

TEST_F(ItkFormats, ObliqueReferenceHoldsColin27sVoxels) {
    const Volume colin = load_volume(kColin27);
    const Volume reference = load_volume((data_dir() / "reference.nii.gz").string());
    EXPECT_TRUE(test::values_of(colin) == test::values_of(reference));
    // Turned 20 degrees about x: a non-axial grid, so the readers' direction handling is tested.
    EXPECT_GT(std::abs(world_of(reference)[2][1]), 0.3);
}

TEST_F(ItkFormats, DicomSeriesLoadsAsTheNiftiOriginal) {
    const Volume reference = load_volume((data_dir() / "reference.nii.gz").string());
    const Volume dicom = load_volume((data_dir() / "dicom").string());
    expect_same_volume(dicom, reference, "DICOM series");
    // Stored value + 24 with rescale intercept -24: the intercept was applied.
    EXPECT_EQ(dicom.source.original_min, reference.source.original_min);
}

// Slice order comes from ImagePositionPatient, not from the file names.
TEST_F(ItkFormats, SlicesAreOrderedByPositionNotName) {
    const fs::path reversed = testing::scratch_dir() / "reversed";
    fs::create_directories(reversed);
    const int last = 180;
    for (int k = 0; k <= last; ++k) {
        char from[32], to[32];
        std::snprintf(from, sizeof from, "slice%04d.dcm", k);
        std::snprintf(to, sizeof to, "slice%04d.dcm", last - k);
        fs::create_symlink(data_dir() / "dicom" / from, reversed / to);
    }
    const Volume reference = load_volume((data_dir() / "reference.nii.gz").string());
    expect_same_volume(load_volume(reversed.string()), reference, "series named in reverse");
}

TEST_F(ItkFormats, AFolderOfTwoSeriesIsRefusedUntilOneIsChosen) {
    const fs::path both = testing::scratch_dir() / "two_series";
    fs::create_directories(both);
    for (const char* series : {"dicom", "dicom_axial"})
        for (const auto& file : fs::directory_iterator(data_dir() / series))
            fs::create_symlink(
                file.path(), both / (std::string(series) + "_" + file.path().filename().string()));
    const std::string error = load_error(both);
    EXPECT_NE(error.find("2 DICOM series in this folder; choose one with --dicom-series UID"),
              std::string::npos)
        << error;
    const std::size_t listed = error.find("\n  ");
    ASSERT_NE(listed, std::string::npos);
    const std::string uid = error.substr(listed + 3, error.find(" (", listed) - listed - 3);
    const Volume chosen = load_volume(both.string(), {.dicom_series = uid});
    EXPECT_EQ(chosen.dims(), (Dims{181, 217, 181}));
}

TEST_F(ItkFormats, MultiFrameDicomLoadsAsTheNiftiOriginal) {
    const Volume reference = load_volume((data_dir() / "reference.nii.gz").string());
    const Volume frames = load_volume((data_dir() / "colin_multiframe.dcm").string());
    expect_same_volume(frames, reference, "multi-frame DICOM");
}

TEST_F(ItkFormats, NrrdAndMetaImageLoadAsTheNiftiOriginal) {
    const Volume reference = load_volume((data_dir() / "reference.nii.gz").string());
    for (const char* name : {"colin.nrrd", "colin.nhdr", "colin.mha", "colin.mhd"}) {
        const Volume v = load_volume((data_dir() / name).string());
        expect_same_volume(v, reference, name);
        EXPECT_EQ(v.source.datatype, DataType::UInt8) << name;
    }
}

TEST_F(ItkFormats, Nifti2AndAnalyzeLoad) {
    const Volume reference = load_volume((data_dir() / "reference.nii.gz").string());
    expect_same_volume(load_volume((data_dir() / "colin_nifti2.nii").string()), reference,
                       "NIfTI-2");
    const Volume big_endian = load_volume((data_dir() / "colin_nifti2_be.nii.gz").string());
    expect_same_volume(big_endian, reference, "NIfTI-2, big-endian int16");
    EXPECT_EQ(big_endian.source.datatype, DataType::Int16);
    // Analyze 7.5 holds no world matrix: the voxels as stored and their size are what it can be
    // held to. (ITK, like nibabel and SPM, takes Analyze as radiological, x running to the left,
    // so the default load mirrors x into RAS order.)
    for (const char* half : {"colin_analyze.hdr", "colin_analyze.img"}) {
        const Volume analyze = load_volume((data_dir() / half).string(), {.keep_file_axes = true});
        ASSERT_EQ(analyze.dims(), reference.dims()) << half;
        EXPECT_TRUE(test::values_of(analyze) == test::values_of(reference)) << half;
        EXPECT_EQ(analyze.spacing(), (Spacing{1, 1, 1})) << half;
        EXPECT_LT(world_of(analyze)[0][0], 0) << half << ": radiological";
    }
}

TEST_F(ItkFormats, TiffStacksLoadAsStoredWithTheGivenSpacing) {
    const Volume colin = load_volume(kColin27);
    for (const char* name : {"colin_stack.tif", "tiff"}) {
        const Volume stack = load_volume((data_dir() / name).string());
        ASSERT_EQ(stack.dims(), colin.dims()) << name;
        EXPECT_TRUE(test::values_of(stack) == test::values_of(colin)) << name;
        EXPECT_EQ(stack.spacing(), (Spacing{1, 1, 1})) << name;
        const Volume spaced =
            load_volume((data_dir() / name).string(), {.spacing = Spacing{0.5f, 0.5f, 2}});
        EXPECT_EQ(spaced.spacing(), (Spacing{0.5f, 0.5f, 2})) << name;
        EXPECT_TRUE(test::values_of(spaced) == test::values_of(colin)) << name;
    }
}

// The index in b of voxel (i, j, k) of a, when b's grid is a's with axes flipped or swapped (as
// dcm2niix flips DICOM's top-down rows): b_index = inverse(Mb) * Ma * a_index, rounded.
struct IndexMap {
    std::array<std::array<int, 4>, 3> m{};  // signed permutation plus integer offsets
    double worst_fraction = 0;              // how far the exact map was from integers
};

IndexMap index_map(const Affine& a, const Affine& b) {
    // inverse of b's 3 x 3 part by cofactors
    const auto& r = b;
    const double det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
                       r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
                       r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
    std::array<std::array<double, 3>, 3> inv{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
            inv[i][j] = (r[i1][j1] * r[i2][j2] - r[i1][j2] * r[i2][j1]) / det;
        }
    IndexMap map;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 4; ++col) {
            double v = 0;
            for (int k = 0; k < 3; ++k) v += inv[row][k] * (a[k][col] - (col == 3 ? b[k][3] : 0));
            map.m[row][col] = static_cast<int>(std::lround(v));
            map.worst_fraction = std::max(map.worst_fraction, std::abs(v - map.m[row][col]));
        }
    return map;
}

TEST_F(ItkFormats, DicomAgreesWithDcm2niixsConversion) {
    const std::string converted = dcm2niix_of("dicom");
    if (converted.empty()) GTEST_SKIP() << "dcm2niix is not installed";
    const Volume referee = load_volume(converted);
    const Volume ours = load_volume((data_dir() / "dicom").string());
    ASSERT_EQ(ours.dims().count(), referee.dims().count());
    const Affine ours_world = world_of(ours), referee_world = world_of(referee);
    const IndexMap map = index_map(ours_world, referee_world);
    EXPECT_LT(map.worst_fraction, 1e-3) << "the grids do not share voxel centres";
    const Dims& d = ours.dims();
    std::int64_t differing = 0;
    for (std::int64_t z = 0; z < d.z; ++z)
        for (std::int64_t y = 0; y < d.y; ++y)
            for (std::int64_t x = 0; x < d.x; ++x) {
                const std::int64_t ijk[3] = {x, y, z};
                std::int64_t b[3];
                for (int row = 0; row < 3; ++row)
                    b[row] = map.m[row][3] + map.m[row][0] * ijk[0] + map.m[row][1] * ijk[1] +
                             map.m[row][2] * ijk[2];
                differing += ours.at(x, y, z) != referee.at(b[0], b[1], b[2]);
            }
    EXPECT_EQ(differing, 0);
    // Both matrices put every voxel of ours at the same place: compare through the index map.
    double worst = 0;
    for (int corner = 0; corner < 8; ++corner) {
        const double ijk[3] = {corner & 1 ? double(d.x - 1) : 0.0,
                               corner & 2 ? double(d.y - 1) : 0.0,
                               corner & 4 ? double(d.z - 1) : 0.0};
        double b[3], squared = 0;
        for (int row = 0; row < 3; ++row)
            b[row] = map.m[row][3] + map.m[row][0] * ijk[0] + map.m[row][1] * ijk[1] +
                     map.m[row][2] * ijk[2];
        for (int row = 0; row < 3; ++row) {
            double delta = ours_world[row][3] - referee_world[row][3];
            for (int col = 0; col < 3; ++col)
                delta += ours_world[row][col] * ijk[col] - referee_world[row][col] * b[col];
            squared += delta * delta;
        }
        worst = std::max(worst, std::sqrt(squared));
    }
    EXPECT_LT(worst, kRefereeToleranceMm) << "corner positions differ by up to " << worst << " mm";
}

// A copy of the generated series, damaged by `damage`, must be refused naming the reason.
std::string damaged_series_error(const fs::path& series, const fs::path& copy,
                                 const std::function<void(const fs::path&)>& damage) {
    fs::remove_all(copy);
    fs::copy(series, copy);
    damage(copy);
    return load_error(copy);
}

void truncate_file(const fs::path& file, std::uintmax_t size) {
    fs::resize_file(file, size);
}

TEST_F(ItkFormats, DamagedFilesAreRefusedByName) {
    const fs::path dir = testing::scratch_dir();
    const fs::path series = data_dir() / "dicom";
    EXPECT_NE(
        damaged_series_error(series, dir / "cut",
                             [](const fs::path& d) { truncate_file(d / "slice0050.dcm", 30000); })
            .find("slice0050.dcm: truncated"),
        std::string::npos);
    EXPECT_NE(damaged_series_error(series, dir / "gap",
                                   [](const fs::path& d) { fs::remove(d / "slice0090.dcm"); })
                  .find("slices are not evenly spaced"),
              std::string::npos);
    // Cut before the pixels, where GDCM would abort (an assertion): refused before it opens it.
    for (std::uintmax_t size : {140, 200, 350, 360, 600, 900}) {
        const std::string error = damaged_series_error(
            series, dir / ("cut_" + std::to_string(size)),
            [size](const fs::path& d) { truncate_file(d / "slice0000.dcm", size); });
        const bool refused = error.find("slice0000.dcm: truncated") != std::string::npos ||
                             error.find("slice0000.dcm: ends after") != std::string::npos;
        EXPECT_TRUE(refused) << size << " bytes: " << error;
    }
    for (const char* name : {"colin.nrrd", "colin.mha"}) {
        fs::copy_file(data_dir() / name, dir / name);
        truncate_file(dir / name, 3000000);
        const std::string error = load_error(dir / name);
        EXPECT_NE(error.find(name), std::string::npos) << error;
    }
}

// dcm2niix's uint16 NIfTI of a uint8 series stores the rows bottom-up; loaded, it must be the
// original grid again, voxel for voxel, so stroke files paint the same anatomy on both.
TEST_F(ItkFormats, Dcm2niixOfAnAxialSeriesLoadsAsTheOriginalGrid) {
    const std::string converted = dcm2niix_of("dicom_axial");
    if (converted.empty()) GTEST_SKIP() << "dcm2niix is not installed";
    const Volume as_stored = load_volume(converted, {.keep_file_axes = true});
    EXPECT_LT(world_of(as_stored)[1][1], 0) << "dcm2niix no longer flips rows; the test is moot";
    const Volume colin = load_volume(kColin27);
    const Volume loaded = load_volume(converted);
    EXPECT_EQ(loaded.source.datatype, DataType::UInt16);
    expect_same_volume(loaded, colin, "dcm2niix of the axial series");
}

TEST(ItkFormatErrors, NameTheFileAndTheReason) {
    const auto dir = testing::scratch_dir();
    const auto empty = dir / "empty_series";
    fs::create_directories(empty);
    auto error_of = [](const fs::path& p) -> std::string {
        try {
            load_volume(p.string());
        } catch (const VolumeError& e) {
            return e.what();
        }
        return "";
    };
    EXPECT_NE(error_of(empty).find("empty_series: no DICOM series"), std::string::npos)
        << error_of(empty);
    const auto nrrd = dir / "broken.nrrd";
    std::ofstream(nrrd) << "NRRD0004\ntype: unsigned char\ndimension: 3\nsizes: 4 4\n\n";
    const std::string nrrd_error = error_of(nrrd);
    EXPECT_NE(nrrd_error.find("broken.nrrd: unreadable"), std::string::npos) << nrrd_error;
    const auto mha = dir / "short.mha";
    std::ofstream(mha) << "ObjectType = Image\nNDims = 3\nDimSize = 64 64 64\nElementType = "
                          "MET_UCHAR\nElementDataFile = LOCAL\n"
                       << std::string(100, 'x');
    const std::string mha_error = error_of(mha);
    EXPECT_NE(mha_error.find("short.mha"), std::string::npos) << mha_error;
    LoadOptions spaced;
    spaced.spacing = Spacing{1, 1, 2};
    try {
        load_volume(mha.string(), spaced);
        ADD_FAILURE() << "a spacing for a MetaImage file was accepted";
    } catch (const VolumeError& e) {
        EXPECT_NE(std::string(e.what()).find("only TIFF stacks take one"), std::string::npos);
    }
}

TEST(Orientation, AffineSurvivesAsQformAndSform) {
    const Affine oblique = {{{0.9659, -0.2432, 0.0885, -62.8},
                             {0.2588, 0.9077, -0.3304, -113.3},
                             {0.0, 0.3420, 0.9397, -109.5}}};
    Orientation o = orientation_from_affine(oblique);
    const Spacing s = spacing_of(oblique);
    EXPECT_LT(corner_distance(voxel_to_world(o, s), oblique, {181, 217, 181}), 1e-4);
    o.sform_code = 0;  // the qform alone, as a reader preferring it sees the file
    EXPECT_LT(corner_distance(voxel_to_world(o, s), oblique, {181, 217, 181}), 0.05);
    Affine flipped = oblique;  // a left-handed grid: qfac -1
    for (auto& row : flipped) row[1] = -row[1];
    Orientation f = orientation_from_affine(flipped);
    EXPECT_EQ(f.qfac, -1.0f);
    f.sform_code = 0;
    EXPECT_LT(corner_distance(voxel_to_world(f, s), flipped, {181, 217, 181}), 0.05);
}

}  // namespace
}  // namespace volpaint
