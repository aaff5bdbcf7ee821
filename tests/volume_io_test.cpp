#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "common/base/byte_order.h"
#include "common/base/file_bytes.h"
#include "common/base/volume_error.h"
#include "common/volume/nifti_header.h"
#include "common/volume/phantom.h"
#include "common/volume/volume_io.h"
#include "tests/scratch_dir.h"
#include "tests/volume_values.h"

namespace volpaint {
namespace {

using testing::scratch_dir;

// A small volume whose values fit every datatype's range (0..100, plus negatives for signed).
Volume ramp_volume(DataType type) {
    Volume v({5, 4, 3}, 1, {0.5f, 1.25f, 2.0f});
    const bool is_signed = type == DataType::Int8 || type == DataType::Int16 ||
                           type == DataType::Int32 || type == DataType::Float32 ||
                           type == DataType::Float64;
    for (std::size_t i = 0; i < v.floats().size(); ++i)
        v.floats()[i] = static_cast<float>(i % 101) - (is_signed ? 40.0f : 0.0f);
    if (type == DataType::Float32 || type == DataType::Float64) v.floats()[7] = 1.5e-6f;
    v.orientation.sform_code = 1;
    v.orientation.srow = {{{0.5f, 0, 0, -10}, {0, 1.25f, 0, -20}, {0, 0, 2, -30}}};
    return v;
}

std::vector<std::uint8_t> read_raw(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void write_raw(const std::filesystem::path& p, const std::vector<std::uint8_t>& bytes) {
    std::ofstream out(p, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
}

std::string error_of(const std::string& path, const LoadOptions& options = {}) {
    try {
        load_volume(path, options);
    } catch (const VolumeError& e) {
        return e.what();
    }
    return "";
}

class EveryDatatype : public ::testing::TestWithParam<std::tuple<DataType, bool, bool>> {};

TEST_P(EveryDatatype, RoundTripsThroughNifti) {
    const auto [type, big_endian, pair] = GetParam();
    const auto dir = scratch_dir();
    const Volume original = ramp_volume(type);
    const std::string path = (dir / (pair ? "v.hdr" : "v.nii")).string();
    write_nifti(path, original, {.datatype = type, .big_endian = big_endian, .pair = pair});
    const Volume back = load_volume(path);
    EXPECT_EQ(back.dims(), original.dims());
    EXPECT_EQ(back.spacing(), original.spacing());
    EXPECT_EQ(back.source.datatype, type);
    EXPECT_EQ(back.orientation.sform_code, 1);
    EXPECT_FLOAT_EQ(back.orientation.srow[2][3], -30.0f);
    EXPECT_EQ(test::values_of(back), test::values_of(original));
    EXPECT_EQ(back.source.nonfinite_count, 0);
}

std::string datatype_case_name(const ::testing::TestParamInfo<EveryDatatype::ParamType>& info) {
    return to_string(std::get<0>(info.param)) + (std::get<1>(info.param) ? "_big" : "_little") +
           (std::get<2>(info.param) ? "_pair" : "_single");
}

INSTANTIATE_TEST_SUITE_P(Nifti, EveryDatatype,
                         ::testing::Combine(::testing::Values(DataType::UInt8, DataType::Int8,
                                                              DataType::Int16, DataType::UInt16,
                                                              DataType::Int32, DataType::UInt32,
                                                              DataType::Float32, DataType::Float64),
                                            ::testing::Bool(), ::testing::Bool()),
                         datatype_case_name);

TEST(Nifti, BigEndianFileReallyIsBigEndian) {
    const auto dir = scratch_dir();
    write_nifti((dir / "v.nii").string(), ramp_volume(DataType::Int16),
                {.datatype = DataType::Int16, .big_endian = true});
    const auto bytes = read_raw(dir / "v.nii");
    EXPECT_EQ(load_value<std::int32_t>(bytes.data(), !host_is_big_endian()), 348);
}

TEST(Nifti, GzipRoundTripAndRgb) {
    const auto dir = scratch_dir();
    const Phantom p = make_rgb_phantom(16, 3);
    const std::string path = (dir / "rgb.nii.gz").string();
    write_nifti(path, p.volume);
    EXPECT_TRUE(is_gzip(read_raw(path)));
    const Volume back = load_volume(path);
    EXPECT_EQ(back.channels(), 3);
    EXPECT_EQ(back.source.datatype, DataType::RGB24);
    EXPECT_EQ(test::values_of(back), test::values_of(p.volume));
}

TEST(Nifti, PairFoundFromEitherHalfAndGzipped) {
    const auto dir = scratch_dir();
    const Volume v = ramp_volume(DataType::UInt8);
    write_nifti((dir / "p.hdr.gz").string(), v, {.datatype = DataType::UInt8, .pair = true});
    EXPECT_TRUE(std::filesystem::exists(dir / "p.img.gz"));
    EXPECT_EQ(test::values_of(load_volume((dir / "p.img.gz").string())), test::values_of(v));
    EXPECT_EQ(test::values_of(load_volume((dir / "p.hdr.gz").string())), test::values_of(v));
    std::filesystem::remove(dir / "p.img.gz");
    EXPECT_NE(error_of((dir / "p.hdr.gz").string()).find("other half"), std::string::npos);
}

// Rewrites one header field of a written .nii file.
template <typename T>
void patch_header(const std::filesystem::path& p, std::size_t offset, T value) {
    auto bytes = read_raw(p);
    store_value<T>(bytes.data() + offset, value, false);
    write_raw(p, bytes);
}

TEST(Nifti, ScalingIsAppliedWhenSlopeIsNonZero) {
    const auto dir = scratch_dir();
    const auto path = dir / "s.nii";
    write_nifti(path.string(), ramp_volume(DataType::Int16), {.datatype = DataType::Int16});
    patch_header<float>(path, 112, 2.0f);   // scl_slope
    patch_header<float>(path, 116, -5.0f);  // scl_inter
    const Volume v = load_volume(path.string());
    const Volume ref = ramp_volume(DataType::Int16);
    for (std::size_t i = 0; i < v.value_count(); ++i)
        ASSERT_FLOAT_EQ(v.value(i), ref.value(i) * 2 - 5);
    patch_header<float>(path, 112, 0.0f);  // slope 0 means "no scaling"
    EXPECT_EQ(test::values_of(load_volume(path.string())), test::values_of(ref));
}

TEST(Nifti, FourDimensionalWithOneVolumeIsAcceptedSeveralRefused) {
    const auto dir = scratch_dir();
    const auto path = dir / "t.nii";
    write_nifti(path.string(), ramp_volume(DataType::UInt8), {.datatype = DataType::UInt8});
    patch_header<std::int16_t>(path, 40, 4);      // dim[0]
    patch_header<std::int16_t>(path, 40 + 8, 1);  // dim[4]
    EXPECT_EQ(load_volume(path.string()).dims(), (Dims{5, 4, 3}));
    patch_header<std::int16_t>(path, 40 + 8, 3);
    EXPECT_NE(error_of(path.string()).find("dim[4] = 3 volumes"), std::string::npos);
}

TEST(BadInput, MissingFile) {
    EXPECT_NE(error_of("no/such/file.nii").find("no/such/file.nii: no such file"),
              std::string::npos);
}

TEST(BadInput, TruncatedHeaderAndPayload) {
    const auto dir = scratch_dir();
    const auto path = dir / "v.nii";
    write_nifti(path.string(), ramp_volume(DataType::Int16), {.datatype = DataType::Int16});
    auto bytes = read_raw(path);
    write_raw(path, {bytes.begin(), bytes.begin() + 200});
    EXPECT_NE(error_of(path.string()).find("truncated NIfTI header"), std::string::npos);
    write_raw(path, {bytes.begin(), bytes.end() - 10});
    const std::string e = error_of(path.string());
    EXPECT_NE(e.find(path.string()), std::string::npos);
    EXPECT_NE(e.find("truncated: header says 120 bytes"), std::string::npos) << e;
}

TEST(BadInput, VoxOffsetDisagreesWithFileSize) {
    const auto dir = scratch_dir();
    const auto path = dir / "v.nii";
    write_nifti(path.string(), ramp_volume(DataType::UInt8), {.datatype = DataType::UInt8});
    patch_header<float>(path, 108, 4096.0f);
    EXPECT_NE(error_of(path.string()).find("at offset 4096"), std::string::npos);
    patch_header<float>(path, 108, 100.0f);
    EXPECT_NE(error_of(path.string()).find("inside the header"), std::string::npos);
}

TEST(BadInput, DimensionsOverflowOrExceedTheMemoryLimit) {
    const auto dir = scratch_dir();
    const auto path = dir / "v.nii";
    write_nifti(path.string(), ramp_volume(DataType::UInt8), {.datatype = DataType::UInt8});
    // The limit counts the voxels as held: 60 uint8 bytes fit 100, not 50 (as float32 they would
    // need 240).
    EXPECT_EQ(load_volume(path.string(), {.max_bytes = 100}).memory_bytes(), 60u);
    EXPECT_NE(error_of(path.string(), {.max_bytes = 50}).find("over the memory limit of 50"),
              std::string::npos);
    // A raw sidecar can state dimensions whose product overflows 64 bits.
    const auto sidecar = dir / "huge.raw.json";
    std::ofstream(sidecar)
        << R"({"format":"volpaint-raw/1","file":"huge.raw","dims":[4294967296,4294967296,4294967296],"datatype":"uint8"})";
    write_raw(dir / "huge.raw", {1, 2, 3});
    EXPECT_NE(error_of((dir / "huge.raw").string()).find("overflow 64 bits"), std::string::npos);
}

TEST(BadInput, UnsupportedDatatypeAndNon3D) {
    const auto dir = scratch_dir();
    const auto path = dir / "v.nii";
    write_nifti(path.string(), ramp_volume(DataType::UInt8), {.datatype = DataType::UInt8});
    patch_header<std::int16_t>(path, 70, 32);  // complex64
    EXPECT_NE(error_of(path.string()).find("unsupported NIfTI datatype 32 (complex64)"),
              std::string::npos);
    patch_header<std::int16_t>(path, 70, 2);
    patch_header<std::int16_t>(path, 40, 2);  // dim[0] = 2
    EXPECT_NE(error_of(path.string()).find("2-D; volpaint needs a 3-D volume"), std::string::npos);
}

TEST(BadInput, CorruptAndTruncatedGzip) {
    const auto dir = scratch_dir();
    const auto path = dir / "v.nii.gz";
    write_nifti(path.string(), make_head_phantom(16, 1).volume);
    auto bytes = read_raw(path);
    auto corrupt = bytes;
    for (std::size_t i = 20; i < 60; ++i) corrupt[i] ^= 0x5a;
    write_raw(path, corrupt);
    EXPECT_NE(error_of(path.string()).find("corrupt gzip stream"), std::string::npos);
    write_raw(path, {bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(bytes.size() / 2)});
    EXPECT_NE(error_of(path.string()).find("truncated gzip stream"), std::string::npos);
}

TEST(BadInput, NonFiniteVoxelsAreCountedThenReplacedOrRejected) {
    const auto dir = scratch_dir();
    Volume v = ramp_volume(DataType::Float32);
    v.floats()[3] = std::numeric_limits<float>::quiet_NaN();
    v.floats()[9] = std::numeric_limits<float>::infinity();
    const auto path = (dir / "nan.nii").string();
    write_nifti(path, v);
    const Volume back = load_volume(path);
    EXPECT_EQ(back.source.nonfinite_count, 2);
    const float lowest = back.source.original_min;
    EXPECT_FLOAT_EQ(lowest, -40.0f);
    EXPECT_EQ(test::values_of(back)[3], lowest);
    EXPECT_EQ(test::values_of(back)[9], lowest);
    EXPECT_NE(error_of(path, {.nonfinite = NonFinitePolicy::Reject}).find("2 NaN/Inf voxels"),
              std::string::npos);
}

TEST(BadInput, NotNiftiAtAll) {
    const auto dir = scratch_dir();
    const auto path = dir / "junk.nii";
    write_raw(path, std::vector<std::uint8_t>(400, 'x'));
    EXPECT_NE(error_of(path.string()).find("not a NIfTI-1 file"), std::string::npos);
}

TEST(RawSidecar, RoundTripBothByteOrders) {
    const auto dir = scratch_dir();
    for (bool big : {false, true}) {
        const Volume v = ramp_volume(DataType::Int16);
        const auto raw = (dir / (big ? "b.raw" : "l.raw")).string();
        write_raw_with_sidecar(raw, v, DataType::Int16, big);
        const Volume back = load_volume(raw);
        EXPECT_EQ(test::values_of(back), test::values_of(v));
        EXPECT_EQ(back.spacing(), v.spacing());
        EXPECT_EQ(test::values_of(load_volume(raw + ".json")), test::values_of(v));
    }
    const Phantom rgb = make_rgb_phantom(8, 2);
    write_raw_with_sidecar((dir / "c.raw").string(), rgb.volume, DataType::RGB24, false);
    EXPECT_EQ(test::values_of(load_volume((dir / "c.raw").string())), test::values_of(rgb.volume));
}

TEST(RawSidecar, BadSidecarsNameTheFieldAndTheFile) {
    const auto dir = scratch_dir();
    const auto sidecar = dir / "v.raw.json";
    write_raw(dir / "v.raw", std::vector<std::uint8_t>(10, 0));
    std::ofstream(sidecar) << "{ not json";
    EXPECT_NE(error_of(sidecar.string()).find("not valid JSON"), std::string::npos);
    std::ofstream(sidecar)
        << R"({"format":"volpaint-raw/1","file":"v.raw","dims":[2,2,2],"datatype":"int16"})";
    const std::string e = error_of(sidecar.string());
    EXPECT_NE(e.find("v.raw: truncated: sidecar says 16 bytes"), std::string::npos) << e;
    std::ofstream(sidecar)
        << R"({"format":"volpaint-raw/1","file":"v.raw","dims":[2,2,2],"datatype":"complex"})";
    EXPECT_NE(error_of(sidecar.string()).find("unknown datatype 'complex'"), std::string::npos);
}

TEST(LabelWriter, MaskRoundTripsAsUint8WithGeometry) {
    const auto dir = scratch_dir();
    Phantom p = make_head_phantom(16, 5);
    p.truth.orientation.qform_code = 1;
    p.truth.orientation.qoffset_x = 12.5f;
    const auto path = (dir / "mask.nii.gz").string();
    write_nifti(path, p.truth);
    const Volume back = load_volume(path);
    EXPECT_EQ(back.source.datatype, DataType::UInt8);
    EXPECT_EQ(back.orientation.qform_code, 1);
    EXPECT_FLOAT_EQ(back.orientation.qoffset_x, 12.5f);
    EXPECT_EQ(load_mask(path).data(), p.truth.data());
}

TEST(Colin27, LoadsWithItsDimensionsSpacingAndRange) {
    const std::string path = "/usr/share/mricron/templates/ch2.nii.gz";
    if (!std::filesystem::exists(path))
        GTEST_SKIP() << "mricron-data is not installed (scripts/setup.sh installs it)";
    const Volume v = load_volume(path);
    EXPECT_EQ(v.dims(), (Dims{181, 217, 181}));
    EXPECT_FLOAT_EQ(v.spacing().x, 1.0f);
    EXPECT_FLOAT_EQ(v.spacing().y, 1.0f);
    EXPECT_FLOAT_EQ(v.spacing().z, 1.0f);
    EXPECT_EQ(v.source.datatype, DataType::UInt8);
    EXPECT_EQ(v.source.nonfinite_count, 0);
    EXPECT_GE(v.source.original_min, 0.0f);
    EXPECT_LE(v.source.original_max, 255.0f);
    EXPECT_GT(v.source.original_max - v.source.original_min, 100.0f);
    const LabelVolume brain = load_mask("/usr/share/mricron/templates/ch2bet.nii.gz");
    EXPECT_EQ(brain.dims(), v.dims());
    EXPECT_GT(brain.count_nonzero(), 1'000'000);
}

}  // namespace
}  // namespace volpaint
