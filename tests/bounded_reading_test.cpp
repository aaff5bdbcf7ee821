// Readers stop at what a header declares: NIfTI's trailing data, gzip members, NRRD sizes, the
// session magic, and ITK's stored bytes against the limit. scripts/bounded_reading_test.sh runs
// the programs on the large hostile files and bounds their memory and time.
#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "common/base/byte_stream.h"
#include "common/base/file_bytes.h"
#include "common/base/volume_error.h"
#include "common/session/session.h"
#include "common/volume/nifti_reader.h"
#include "common/volume/nrrd_header.h"
#include "common/volume/volume_io.h"
#include "common/volume/voxel_codec.h"
#include "tests/scratch_dir.h"
#include "tests/session_load_error.h"
#include "tests/volume_values.h"

namespace volpaint {
namespace {

using testing::scratch_dir;

std::vector<std::uint8_t> file_bytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void append(const std::filesystem::path& p, const std::vector<std::uint8_t>& bytes) {
    std::ofstream out(p, std::ios::binary | std::ios::app);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
}

// `bytes` as one gzip member.
std::vector<std::uint8_t> gzip_member(const std::vector<std::uint8_t>& bytes,
                                      const std::filesystem::path& scratch) {
    write_file_atomically(scratch.string(), bytes, true);
    return file_bytes(scratch);
}

Volume small_volume() {
    Volume v({6, 5, 4}, 1);
    for (std::size_t i = 0; i < v.floats().size(); ++i) v.floats()[i] = static_cast<float>(i);
    return v;
}

std::string load_error(const std::string& path, const LoadOptions& options = {}) {
    try {
        load_volume(path, options);
    } catch (const VolumeError& e) {
        return e.what();
    }
    return "";
}

TEST(BoundedReading, GzipMembersAfterTheVoxelsPastTheSlackAreRefusedByName) {
    const auto dir = scratch_dir();
    const auto path = dir / "v.nii.gz";
    write_nifti(path.string(), small_volume());
    append(path, gzip_member(std::vector<std::uint8_t>(1000), dir / "small.gz"));
    EXPECT_EQ(test::values_of(load_volume(path.string())),
              test::values_of(small_volume()));  // within the slack
    append(path, gzip_member(std::vector<std::uint8_t>(kNiftiTrailingSlack), dir / "big.gz"));
    const std::string e = load_error(path.string());
    EXPECT_NE(e.find("v.nii.gz: trailing data: more than 1048576 bytes follow the 480 bytes of "
                     "voxel data the header declares at offset 352 (inflated)"),
              std::string::npos)
        << e;
}

TEST(BoundedReading, UncompressedTrailingDataIsRefusedToo) {
    const auto dir = scratch_dir();
    const auto path = dir / "v.nii";
    write_nifti(path.string(), small_volume());
    append(path, std::vector<std::uint8_t>(kNiftiTrailingSlack + 1));
    const std::string e = load_error(path.string());
    EXPECT_NE(e.find("v.nii: trailing data: more than 1048576 bytes follow the 480 bytes"),
              std::string::npos)
        << e;
    EXPECT_EQ(e.find("(inflated)"), std::string::npos) << e;
}

TEST(BoundedReading, NiftiInMemoryStopsAtTheDeclaredVoxelsToo) {
    const auto dir = scratch_dir();
    const auto path = dir / "v.nii.gz";
    write_nifti(path.string(), small_volume());
    auto bytes = file_bytes(path);
    EXPECT_EQ(test::values_of(load_nifti_from_memory(bytes, "mem")),
              test::values_of(small_volume()));
    const auto zeros = gzip_member(std::vector<std::uint8_t>(2 * kNiftiTrailingSlack), dir / "z");
    bytes.insert(bytes.end(), zeros.begin(), zeros.end());
    EXPECT_THROW(load_nifti_from_memory(bytes, "mem"), VolumeError);
}

TEST(BoundedReading, AGzippedRawFileIsInflatedOnlyAsFarAsItsSidecarSays) {
    const auto dir = scratch_dir();
    std::vector<std::uint8_t> voxels(2 * 3 * 4 + 10);  // 10 bytes of offset first
    for (std::size_t i = 0; i < voxels.size(); ++i) voxels[i] = static_cast<std::uint8_t>(i);
    write_file_atomically((dir / "v.raw").string(), voxels, true);
    std::ofstream(dir / "v.raw.json") << R"({"format": "volpaint-raw/1", "file": "v.raw",
        "dims": [2, 3, 4], "datatype": "uint8", "offset": 10})";
    const Volume v = load_volume((dir / "v.raw").string(), {.keep_file_axes = true});
    EXPECT_EQ(test::values_of(v).front(), 10.0f);
    EXPECT_EQ(test::values_of(v).back(), 33.0f);
    std::ofstream(dir / "v.raw.json") << R"({"format": "volpaint-raw/1", "file": "v.raw",
        "dims": [200, 300, 400], "datatype": "float64", "offset": 10})";
    const std::string e = load_error((dir / "v.raw").string());
    EXPECT_NE(e.find("v.raw: truncated: sidecar says 192000000 bytes at offset 10, the file holds "
                     "34"),
              std::string::npos)
        << e;
}

TEST(BoundedReading, AStreamReadsAcrossGzipMembersOnlyAsFarAsAsked) {
    const auto dir = scratch_dir();
    std::vector<std::uint8_t> all;
    for (int m = 0; m < 3; ++m) {
        std::vector<std::uint8_t> part(1000 + m);
        for (std::size_t i = 0; i < part.size(); ++i) part[i] = static_cast<std::uint8_t>(m + i);
        const auto member = gzip_member(part, dir / "m.gz");
        append(dir / "all.gz", member);
        all.insert(all.end(), part.begin(), part.end());
    }
    ByteStream in = ByteStream::open_file((dir / "all.gz").string());
    EXPECT_TRUE(in.compressed());
    std::vector<std::uint8_t> got(1500);
    EXPECT_EQ(in.read(got), 1500u);  // across the first member's end
    EXPECT_TRUE(std::equal(got.begin(), got.end(), all.begin()));
    EXPECT_EQ(in.skip(10000), all.size() - 1500);
    EXPECT_EQ(in.position(), all.size());
    EXPECT_EQ(in.read(got), 0u);
}

TEST(BoundedReading, AGzippedSessionIsRefusedByItsMagicBeforeInflating) {
    const auto dir = scratch_dir();
    std::vector<std::uint8_t> inside(64, 0);
    std::memcpy(inside.data(), "VPSESS01", 8);  // would pass the magic once inflated
    write_file_atomically((dir / "s.vps").string(), inside, true);
    EXPECT_NE(testing::session_load_error((dir / "s.vps").string())
                  .find("s.vps: not a volpaint session file (no VPSESS01 header)"),
              std::string::npos);
}

std::span<const std::uint8_t> text_bytes(const std::string& text) {
    return {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()};
}

TEST(BoundedReading, NrrdLayoutsAndWhatTheirFilesCanHold) {
    const std::string attached =
        "NRRD0004\n# a comment\ntype: double\nencoding: gzip\nbyte skip: 4\n\n";
    const NrrdLayout a = parse_nrrd_layout(text_bytes(attached + "xxxx"), "a.nrrd");
    EXPECT_EQ(a.encoding, "gzip");
    EXPECT_EQ(a.header_bytes, attached.size());
    EXPECT_EQ(a.byte_skip, 4);
    EXPECT_TRUE(a.data_file.empty());
    // 1032:1 is deflate's best: 1000 bytes after the header inflate to at most 1,032,000.
    EXPECT_FALSE(nrrd_shortfall(a, 1'032'000, 8, attached.size() + 4 + 1000));
    EXPECT_TRUE(nrrd_shortfall(a, 2'000'000, 8, attached.size() + 4 + 1000));

    const NrrdLayout d = parse_nrrd_layout(text_bytes("NRRD0005\ndata file: v.raw\n"), "d.nhdr");
    EXPECT_EQ(d.data_file, "v.raw");
    EXPECT_EQ(d.encoding, "raw");
    EXPECT_FALSE(nrrd_shortfall(d, 4096, 4, 4096));
    const auto why = nrrd_shortfall(d, 4096, 4, 4095);
    ASSERT_TRUE(why);
    EXPECT_EQ(*why,
              "truncated: the header declares 4096 bytes of raw voxel data, the file holds "
              "4095 bytes");
    EXPECT_TRUE(
        parse_nrrd_layout(text_bytes("NRRD0004\ndata file: LIST\na\nb\n"), "l.nhdr").several_files);
    const NrrdLayout t = parse_nrrd_layout(text_bytes("NRRD0004\nencoding: text\n\n"), "t");
    EXPECT_TRUE(nrrd_shortfall(t, 4 * 100, 4, 150));  // 100 values need 199 characters
    EXPECT_FALSE(nrrd_shortfall(t, 4 * 100, 4, t.header_bytes + 199));

    EXPECT_THROW(parse_nrrd_layout(text_bytes("P5\n"), "x"), VolumeError);
    EXPECT_THROW(parse_nrrd_layout(text_bytes("NRRD0004\nencoding: lzma\n\n"), "x"), VolumeError);
    EXPECT_THROW(parse_nrrd_layout(text_bytes("NRRD0004\ntype: float\n"), "x"), VolumeError);
}

void write_text(const std::filesystem::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

TEST(BoundedReading, ANrrdShorterThanItsHeaderIsRefusedBeforeItsBufferIsMade) {
    const auto dir = scratch_dir();
    const std::string header =
        "NRRD0004\ntype: double\ndimension: 3\nsizes: 400 400 400\nencoding: raw\n"
        "endian: little\n\n";
    write_text(dir / "v.nrrd", header + std::string(1024, '\0'));
    const std::string e = load_error((dir / "v.nrrd").string());
    EXPECT_NE(e.find("v.nrrd: truncated: the header declares 512000000 bytes of raw voxel data, "
                     "the file holds 1024 bytes"),
              std::string::npos)
        << e;
    // The limit counts the doubles as stored (8 bytes a value), not only their float copy.
    write_text(dir / "s.nrrd",
               "NRRD0004\ntype: double\ndimension: 3\nsizes: 8 8 8\nencoding: raw\n"
               "endian: little\n\n" +
                   std::string(8 * 512, '\0'));
    EXPECT_EQ(load_volume((dir / "s.nrrd").string()).dims(), (Dims{8, 8, 8}));
    const std::string limit = load_error((dir / "s.nrrd").string(), {.max_bytes = 3000});
    EXPECT_NE(limit.find("volume needs 4096 bytes as stored (8 bytes a value), over the memory "
                         "limit of 3000 bytes"),
              std::string::npos)
        << limit;
}

TEST(BoundedReading, StoredValuesWidenToFloatInPlace) {
    std::vector<float> values(5);
    const std::int16_t stored[5] = {-3, 0, 7, 32767, -32768};
    std::memcpy(values.data(), stored, sizeof stored);
    widen_in_place(DataType::Int16, values);
    EXPECT_EQ(values, (std::vector<float>{-3, 0, 7, 32767, -32768}));
    std::vector<float> bytes(4);
    const std::uint8_t b[4] = {1, 2, 255, 0};
    std::memcpy(bytes.data(), b, 4);
    widen_in_place(DataType::UInt8, bytes);
    EXPECT_EQ(bytes, (std::vector<float>{1, 2, 255, 0}));
    EXPECT_THROW(widen_in_place(DataType::Float64, bytes), std::invalid_argument);
}

}  // namespace
}  // namespace volpaint
