// The sources that read a file in pieces present what load_volume gives for the same file: the
// same grid, spacing, orientation and, through the ValueMap, the same value at every voxel, for
// every format read in place (NIfTI, a .hdr/.img pair, raw + sidecar, MetaImage, NRRD, TIFF), for
// files stored in the other byte order and for files whose axes are reordered to RAS.
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tiffio.h>

#include "common/base/byte_order.h"
#include "common/base/volume_error.h"
#include "common/volume/brick_cache.h"
#include "common/volume/file_voxel_source.h"
#include "common/volume/in_memory_source.h"
#include "common/volume/open_source.h"
#include "common/volume/read_values.h"
#include "common/volume/tiff_stack_source.h"
#include "common/volume/volume_io.h"
#include "common/volume/voxel_codec.h"
#include "common/volume/voxel_file_layout.h"
#include "tests/scratch_dir.h"
#include "tests/volume_values.h"

namespace volpaint {
namespace {

namespace fs = std::filesystem;
using testing::scratch_dir;

// Values distinct per voxel, negative ones included, on a grid whose sizes all differ.
Volume ramp(Dims dims = {13, 7, 5}, float low = -50) {
    Volume v(dims, 1, {0.5f, 1.25f, 2.0f});
    for (std::size_t i = 0; i < v.floats().size(); ++i)
        v.floats()[i] = low + static_cast<float>(i % 997);
    v.orientation.sform_code = 1;
    v.orientation.srow = {{{0.5f, 0, 0, -10}, {0, 1.25f, 0, -20}, {0, 0, 2, -30}}};
    return v;
}

VoxelBox whole(const SourceLayout& layout) {
    const Dims& d = layout.dims();
    return {{0, 0, 0}, {d.x, d.y, d.z}};
}

// Every voxel through the source equals load_volume's value, and the geometry is the same.
void expect_source_matches_load(const VoxelSource& source, const std::string& path,
                                const LoadOptions& options = {}) {
    SCOPED_TRACE(path);
    const Volume want = load_volume(path, options);
    const SourceLayout& layout = source.layout();
    ASSERT_EQ(layout.dims(), want.dims());
    ASSERT_EQ(layout.channels, want.channels());
    EXPECT_EQ(layout.spacing, want.spacing());
    EXPECT_EQ(layout.orientation.sform_code, want.orientation.sform_code);
    EXPECT_EQ(layout.orientation.qform_code, want.orientation.qform_code);
    EXPECT_EQ(layout.orientation.srow, want.orientation.srow);
    std::vector<float> got(want.value_count());
    read_values(source, 0, whole(layout), got);
    EXPECT_EQ(got, test::values_of(want));
    // A box inside, not starting at the origin.
    const Dims& d = layout.dims();
    const VoxelBox box{{1, 2, 1}, {d.x - 1, d.y, d.z - 1}};
    std::vector<float> part(static_cast<std::size_t>(box.count()) * want.channels());
    read_values(source, 0, box, part);
    std::size_t i = 0;
    for (std::int64_t z = box.lo[2]; z < box.hi[2]; ++z)
        for (std::int64_t y = box.lo[1]; y < box.hi[1]; ++y)
            for (std::int64_t x = box.lo[0]; x < box.hi[0]; ++x)
                for (int c = 0; c < want.channels(); ++c)
                    ASSERT_EQ(part[i++], want.at(x, y, z, c)) << x << "," << y << "," << z;
}

// Opened by open_source, which must read it in place (not load it whole).
void expect_read_in_place(const std::string& path, const LoadOptions& options = {}) {
    const auto source = open_source(path, options);
    EXPECT_EQ(dynamic_cast<const InMemorySource*>(source.get()), nullptr)
        << path << " was loaded whole instead of read in place";
    expect_source_matches_load(*source, path, options);
    // And the same through a brick cache in front.
    const BrickCache cached(std::shared_ptr<const VoxelSource>(open_source(path, options)),
                            1 << 20);
    expect_source_matches_load(cached, path, options);
}

std::string open_error(const std::string& path, const LoadOptions& options = {}) {
    try {
        open_source(path, options);
    } catch (const VolumeError& e) {
        return e.what();
    }
    return "";
}

void write_bytes(const fs::path& path, const std::string& head,
                 const std::vector<std::uint8_t>& body) {
    std::ofstream out(path, std::ios::binary);
    out << head;
    out.write(reinterpret_cast<const char*>(body.data()),
              static_cast<std::streamsize>(body.size()));
}

void cut_to(const fs::path& path, std::uintmax_t size) {
    fs::resize_file(path, size);
}

TEST(FileSources, NiftiOfEveryPresentedTypeAndByteOrder) {
    const auto dir = scratch_dir();
    for (DataType type :
         {DataType::UInt8, DataType::Int8, DataType::Int16, DataType::UInt16, DataType::Float32})
        for (bool big : {false, true}) {
            const bool is_unsigned = type == DataType::UInt8 || type == DataType::UInt16;
            const Volume v = ramp({13, 7, 5}, is_unsigned ? 0 : -50);
            Volume small = v;
            for (float& x : small.floats()) x = std::fmod(x, 120.0f);  // int8's range
            const std::string path =
                (dir / ("v_" + to_string(type) + (big ? "_be" : "") + ".nii")).string();
            write_nifti(path, small, {.datatype = type, .big_endian = big});
            expect_read_in_place(path);
        }
}

TEST(FileSources, NiftiPairAndRgb) {
    const auto dir = scratch_dir();
    write_nifti((dir / "p.hdr").string(), ramp(), {.datatype = DataType::Int16, .pair = true});
    expect_read_in_place((dir / "p.hdr").string());
    expect_read_in_place((dir / "p.img").string());
    Volume rgb({6, 5, 4}, 3, {1, 1, 1});
    for (std::size_t i = 0; i < rgb.floats().size(); ++i) rgb.floats()[i] = float(i % 251);
    write_nifti((dir / "rgb.nii").string(), rgb);
    // write_nifti stores a 3-channel volume as RGB24.
    expect_read_in_place((dir / "rgb.nii").string());
}

TEST(FileSources, NiftiScaledValuesGoThroughTheValueMap) {
    const auto dir = scratch_dir();
    const std::string path = (dir / "s.nii").string();
    write_nifti(path, ramp(), {.datatype = DataType::Int16});
    // Set scl_slope / scl_inter in the written header (offsets 112 and 116 of NIfTI-1).
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    const float slope = 0.37f, inter = -4.5f;
    f.seekp(112);
    f.write(reinterpret_cast<const char*>(&slope), 4);
    f.write(reinterpret_cast<const char*>(&inter), 4);
    f.close();
    const auto source = open_source(path);
    EXPECT_EQ(source->layout().map, (ValueMap{slope, inter}));
    expect_read_in_place(path);
}

// A file stored LPS (x and y running left and back) and one whose axes are permuted: the source
// flips and permutes at read time as load_volume reorders.
TEST(FileSources, FlippedAndPermutedFilesPresentTheRasGrid) {
    const auto dir = scratch_dir();
    Volume lps = ramp();
    lps.orientation.srow = {{{-0.5f, 0, 0, 10}, {0, -1.25f, 0, 20}, {0, 0, 2, -30}}};
    write_nifti((dir / "lps.nii").string(), lps, {.datatype = DataType::Int16});
    expect_read_in_place((dir / "lps.nii").string());
    Volume permuted = ramp();
    // Voxel axis 0 runs down (-z), 1 runs right (+x), 2 runs forward (+y).
    permuted.orientation.srow = {{{0, 1.25f, 0, 1}, {0, 0, 2, 2}, {-0.5f, 0, 0, 3}}};
    write_nifti((dir / "perm.nii").string(), permuted,
                {.datatype = DataType::UInt16, .big_endian = true});
    const auto source = open_source((dir / "perm.nii").string());
    EXPECT_EQ(source->layout().dims(), (Dims{7, 5, 13}));
    expect_read_in_place((dir / "perm.nii").string());
    // Kept in the file's axes when asked.
    expect_read_in_place((dir / "perm.nii").string(), {.keep_file_axes = true});
}

// Both ways of reading the file, along rows that run forward in it (read as whole spans) and
// along flipped and permuted ones (gathered voxel by voxel).
TEST(FileSources, MappedAndPreadReadTheSame) {
    const auto dir = scratch_dir();
    const std::array<std::array<std::array<float, 4>, 3>, 2> matrices{
        {{{{0.5f, 0, 0, -10}, {0, 1.25f, 0, -20}, {0, 0, 2, -30}}},
         {{{-0.5f, 0, 0, 10}, {0, 0, 2, 20}, {0, 1.25f, 0, -30}}}}};
    for (std::size_t m = 0; m < matrices.size(); ++m) {
        Volume v = ramp();
        v.orientation.srow = matrices[m];
        const std::string path = (dir / "v").string() + std::to_string(m) + ".nii";
        write_nifti(path, v, {.datatype = DataType::Int16, .big_endian = true});
        const VoxelFileLayout file = *nifti_voxel_file(path);
        const FileVoxelSource mapped(file, false, FileAccess::Mapped);
        const FileVoxelSource pread(file, false, FileAccess::Pread);
        expect_source_matches_load(mapped, path);
        expect_source_matches_load(pread, path);
    }
}

TEST(FileSources, RawWithSidecarInBothByteOrders) {
    const auto dir = scratch_dir();
    for (bool big : {false, true})
        for (DataType type : {DataType::UInt16, DataType::Int16, DataType::Float32}) {
            const std::string raw =
                (dir / ("v_" + to_string(type) + (big ? "_be" : "") + ".raw")).string();
            write_raw_with_sidecar(raw, ramp({13, 7, 5}, type == DataType::UInt16 ? 0 : -50), type,
                                   big);
            expect_read_in_place(raw);
            expect_read_in_place(raw + ".json");
        }
}

// A MetaImage: LOCAL data after the header, big-endian, its axes flipped by the matrix; and a
// .mhd naming a raw file with a header to skip.
TEST(FileSources, MetaImageLocalAndDetached) {
    const auto dir = scratch_dir();
    const Volume v = ramp({13, 7, 5}, 0);
    const auto be = encode_voxels(v.floats(), DataType::UInt16, !host_is_big_endian());
    const auto header = [](const std::string& type) {
        return "ObjectType = Image\nNDims = 3\nDimSize = 13 7 5\nElementSpacing = 0.5 1.25 2\n"
               "Offset = 1 2 3\nElementType = " +
               type + "\n";
    };
    write_bytes(dir / "v.mha",
                header("MET_USHORT") +
                    "TransformMatrix = 1 0 0 0 -1 0 0 0 -1\nBinaryData = True\n"
                    "BinaryDataByteOrderMSB = True\nElementDataFile = LOCAL\n",
                be);
    expect_read_in_place((dir / "v.mha").string());
    write_bytes(dir / "d.raw", std::string(100, '#'),
                encode_voxels(v.floats(), DataType::Int16, host_is_big_endian()));
    write_bytes(dir / "d.mhd",
                header("MET_SHORT") +
                    "HeaderSize = 100\nBinaryDataByteOrderMSB = False\nElementDataFile = d.raw\n",
                {});
    expect_read_in_place((dir / "d.mhd").string());
}

TEST(FileSources, NrrdAttachedAndDetached) {
    const auto dir = scratch_dir();
    const Volume v = ramp();
    const auto be = encode_voxels(v.floats(), DataType::Int16, !host_is_big_endian());
    const auto header = [](const std::string& type) {
        return "NRRD0004\ntype: " + type +
               "\ndimension: 3\nsizes: 13 7 5\nspace: left-posterior-superior\n"
               "space directions: (0.5,0,0) (0,1.25,0) (0,0,2)\nspace origin: (1,2,3)\n";
    };
    write_bytes(dir / "v.nrrd", header("short") + "endian: big\nencoding: raw\n\n", be);
    expect_read_in_place((dir / "v.nrrd").string());
    write_bytes(dir / "d.raw", "",
                encode_voxels(v.floats(), DataType::Float32, host_is_big_endian()));
    write_bytes(dir / "d.nhdr",
                header("float") + "endian: little\nencoding: raw\ndata file: d.raw\n\n", {});
    expect_read_in_place((dir / "d.nhdr").string());
}

// Pages written with libtiff, several rows to a strip so reads cross strips.
void write_tiff_pages(const fs::path& path, const Volume& v, std::int64_t z0, std::int64_t z1,
                      DataType type) {
    TIFF* tiff = TIFFOpen(path.c_str(), "w");
    ASSERT_NE(tiff, nullptr);
    const bool rgb = type == DataType::RGB24;
    const int bits = rgb || type == DataType::UInt8 ? 8 : type == DataType::Float32 ? 32 : 16;
    for (std::int64_t z = z0; z < z1; ++z) {
        TIFFSetField(tiff, TIFFTAG_IMAGEWIDTH, std::uint32_t(v.dims().x));
        TIFFSetField(tiff, TIFFTAG_IMAGELENGTH, std::uint32_t(v.dims().y));
        TIFFSetField(tiff, TIFFTAG_SAMPLESPERPIXEL, rgb ? 3 : 1);
        TIFFSetField(tiff, TIFFTAG_BITSPERSAMPLE, bits);
        TIFFSetField(tiff, TIFFTAG_SAMPLEFORMAT,
                     type == DataType::Float32 ? SAMPLEFORMAT_IEEEFP : SAMPLEFORMAT_UINT);
        TIFFSetField(tiff, TIFFTAG_PHOTOMETRIC, rgb ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK);
        TIFFSetField(tiff, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
        TIFFSetField(tiff, TIFFTAG_ROWSPERSTRIP, 3);
        TIFFSetField(tiff, TIFFTAG_COMPRESSION, COMPRESSION_LZW);
        const std::size_t per_row = std::size_t(v.dims().x) * v.channels();
        const std::span<const float> plane(v.floats().data() + v.index(0, 0, z),
                                           per_row * std::size_t(v.dims().y));
        const auto bytes = encode_voxels(plane, rgb ? DataType::UInt8 : type, false);
        for (std::int64_t y = 0; y < v.dims().y; ++y)
            TIFFWriteScanline(tiff,
                              const_cast<std::uint8_t*>(bytes.data()) + y * (per_row * bits / 8),
                              std::uint32_t(y), 0);
        TIFFWriteDirectory(tiff);
    }
    TIFFClose(tiff);
}

TEST(FileSources, TiffMultiPageAndFolder) {
    const auto dir = scratch_dir();
    const Volume v = ramp({13, 10, 5}, 0);
    for (DataType type : {DataType::UInt8, DataType::UInt16, DataType::Float32}) {
        Volume small = v;
        for (float& x : small.floats()) x = std::fmod(x, 250.0f);
        const fs::path file = dir / ("m_" + to_string(type) + ".tif");
        write_tiff_pages(file, small, 0, small.dims().z, type);
        const TiffStackSource source(file.string(), std::nullopt);
        expect_source_matches_load(source, file.string());
        expect_read_in_place(file.string());
    }
    fs::create_directories(dir / "stack");
    for (std::int64_t z = 0; z < v.dims().z; ++z)
        write_tiff_pages(dir / "stack" / (std::to_string(100 + z) + ".tif"), v, z, z + 1,
                         DataType::UInt16);
    expect_read_in_place((dir / "stack").string());
    expect_read_in_place((dir / "stack").string(), {.spacing = Spacing{0.5f, 0.5f, 3.0f}});
    Volume rgb({9, 8, 3}, 3, {1, 1, 1});
    for (std::size_t i = 0; i < rgb.floats().size(); ++i) rgb.floats()[i] = float(i % 251);
    write_tiff_pages(dir / "rgb.tif", rgb, 0, 3, DataType::RGB24);
    expect_read_in_place((dir / "rgb.tif").string());
}

// A file shorter than its header declares is refused by name before any byte is mapped (a read
// past a mapped file's end would be SIGBUS).
TEST(FileSources, TruncatedFilesAreRefusedByName) {
    const auto dir = scratch_dir();
    const std::string nii = (dir / "cut.nii").string();
    write_nifti(nii, ramp(), {.datatype = DataType::Int16});
    cut_to(nii, fs::file_size(nii) - 10);
    std::string error = open_error(nii);
    EXPECT_NE(error.find(nii), std::string::npos) << error;
    EXPECT_NE(error.find("truncated"), std::string::npos) << error;

    const std::string raw = (dir / "cut.raw").string();
    write_raw_with_sidecar(raw, ramp(), DataType::UInt16, false);
    cut_to(raw, 100);
    error = open_error(raw);
    EXPECT_NE(error.find("cut.raw"), std::string::npos) << error;
    EXPECT_NE(error.find("truncated"), std::string::npos) << error;

    const Volume v = ramp({13, 7, 5}, 0);
    write_bytes(dir / "cut.mha",
                "ObjectType = Image\nNDims = 3\nDimSize = 13 7 5\nElementType = MET_USHORT\n"
                "ElementDataFile = LOCAL\n",
                std::vector<std::uint8_t>(300, 1));
    error = open_error((dir / "cut.mha").string());
    EXPECT_NE(error.find("cut.mha"), std::string::npos) << error;
    EXPECT_NE(error.find("truncated"), std::string::npos) << error;

    write_bytes(dir / "cut.nrrd",
                "NRRD0004\ntype: short\ndimension: 3\nsizes: 13 7 5\nendian: little\n"
                "encoding: raw\n\n",
                std::vector<std::uint8_t>(300, 1));
    error = open_error((dir / "cut.nrrd").string());
    EXPECT_NE(error.find("cut.nrrd"), std::string::npos) << error;
    EXPECT_NE(error.find("truncated"), std::string::npos) << error;
}

TEST(FileSources, OtherFormatsAreServedFromMemory) {
    const auto dir = scratch_dir();
    const std::string gz = (dir / "v.nii.gz").string();
    write_nifti(gz, ramp(), {.datatype = DataType::Int16});
    const auto source = open_source(gz);
    EXPECT_NE(dynamic_cast<const InMemorySource*>(source.get()), nullptr);
    expect_source_matches_load(*source, gz);
    // No cache in front of a volume held in memory already.
    const auto cached = open_cached_source(gz);
    EXPECT_EQ(dynamic_cast<const BrickCache*>(cached.get()), nullptr);
    write_nifti((dir / "u.nii").string(), ramp(), {.datatype = DataType::Int16});
    EXPECT_NE(dynamic_cast<const BrickCache*>(open_cached_source((dir / "u.nii").string()).get()),
              nullptr);
}

TEST(FileSources, AGzipNiftiAboveTheBudgetNamesTheConversion) {
    const auto dir = scratch_dir();
    const std::string gz = (dir / "big.nii.gz").string();
    write_nifti(gz, ramp({64, 64, 64}), {.datatype = DataType::Int16});  // 512 KiB of voxels
    const std::string error = open_error(gz, {.memory_budget = 256 << 10});
    EXPECT_NE(error.find(gz), std::string::npos) << error;
    EXPECT_NE(error.find("cannot be read in pieces"), std::string::npos) << error;
    EXPECT_NE(error.find("volpaint-trainer --convert-to-bdv"), std::string::npos) << error;
    EXPECT_EQ(open_error(gz, {.memory_budget = 1 << 20}), "");
}

}  // namespace
}  // namespace volpaint
