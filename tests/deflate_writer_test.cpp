// Exports compressed as several gzip members in parallel: each member stands alone (RFC 1952),
// their concatenation inflates to the input, and an exported volume reads back bitwise equal.
#include "common/volume/deflate_writer.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <thread>
#include <utility>

#include <gtest/gtest.h>

#include "common/base/file_bytes.h"
#include "common/base/volume_error.h"
#include "common/volume/volume_io.h"
#include "tests/scratch_dir.h"
#include "tests/volume_values.h"

namespace volpaint {
namespace {

using testing::scratch_dir;

std::vector<std::uint8_t> read_raw(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

// Inflates one gzip member at the front of `bytes` on its own, as gzip(1) and nibabel do member by
// member; returns its bytes and how much input it used.
std::pair<std::vector<std::uint8_t>, std::size_t> inflate_one_member(
    std::span<const std::uint8_t> bytes) {
    z_stream zs{};
    EXPECT_EQ(inflateInit2(&zs, 16 + 15), Z_OK);  // gzip only: no zlib header accepted
    std::vector<std::uint8_t> out(1 << 16);
    zs.next_in = const_cast<Bytef*>(bytes.data());
    zs.avail_in = static_cast<uInt>(bytes.size());
    int rc = Z_OK;
    while (rc == Z_OK) {
        if (zs.total_out == out.size()) out.resize(out.size() * 2);
        zs.next_out = out.data() + zs.total_out;
        zs.avail_out = static_cast<uInt>(out.size() - zs.total_out);
        rc = inflate(&zs, Z_NO_FLUSH);
    }
    EXPECT_EQ(rc, Z_STREAM_END);
    out.resize(zs.total_out);
    const std::size_t used = zs.total_in;
    inflateEnd(&zs);
    return {out, used};
}

// Every member of a multi-member gzip file, each inflated independently.
std::vector<std::vector<std::uint8_t>> inflate_members(std::span<const std::uint8_t> bytes) {
    std::vector<std::vector<std::uint8_t>> members;
    while (!bytes.empty() && !::testing::Test::HasFailure()) {
        auto [member, used] = inflate_one_member(bytes);
        members.push_back(std::move(member));
        bytes = bytes.subspan(used);
    }
    return members;
}

std::vector<std::uint8_t> noisy_bytes(std::size_t n) {
    std::mt19937 rng(14);
    std::vector<std::uint8_t> bytes(n);
    for (std::size_t i = 0; i < n; ++i) bytes[i] = i % 7 ? static_cast<std::uint8_t>(rng()) : 0;
    return bytes;
}

std::vector<std::uint8_t> joined(const std::vector<std::vector<std::uint8_t>>& parts) {
    std::vector<std::uint8_t> out;
    for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
    return out;
}

// Byte counts that grow like Fibonacci numbers give the deepest Huffman tree there is: past
// DEFLATE's 15 bits unless the code is limited.
std::vector<std::uint8_t> fibonacci_skewed_bytes() {
    std::vector<std::uint8_t> bytes;
    std::uint64_t a = 1, b = 1;
    for (int symbol = 0; symbol < 24; ++symbol) {
        bytes.insert(bytes.end(), a, static_cast<std::uint8_t>(symbol));
        b = std::exchange(a, a + b);
    }
    std::shuffle(bytes.begin(), bytes.end(), std::mt19937(3));
    return bytes;
}

// Shannon's bound of the byte histogram, in bits per byte.
double entropy_bits(const std::vector<std::uint8_t>& bytes) {
    std::vector<double> freq(256, 0.0);
    for (const std::uint8_t b : bytes) freq[b] += 1;
    double bits = 0;
    for (const double f : freq)
        if (f > 0) bits -= f / double(bytes.size()) * std::log2(f / double(bytes.size()));
    return bits;
}

TEST(GzipMembers, OneMemberInflatesToTheInputWhateverTheBytes) {
    std::vector<std::vector<std::uint8_t>> inputs = {
        {},
        std::vector<std::uint8_t>(1000, 7),  // one byte value
        noisy_bytes(256 * 1024 + 1),         // literals only, past a block
        noisy_bytes(1 << 20),
        fibonacci_skewed_bytes(),
    };
    std::vector<std::uint8_t> uniform(1 << 16);
    for (std::size_t i = 0; i < uniform.size(); ++i) uniform[i] = static_cast<std::uint8_t>(i);
    inputs.push_back(uniform);
    for (const auto& input : inputs) {
        const auto members = gzip_members(input, "test", {.member_bytes = 2 << 20});
        ASSERT_EQ(members.size(), 1u);
        const auto [inflated, used] = inflate_one_member(members[0]);
        EXPECT_EQ(used, members[0].size()) << input.size() << " bytes";
        EXPECT_EQ(inflated, input) << input.size() << " bytes";
        // Literals cost at most about a bit more than the entropy; headers are small.
        EXPECT_LE(double(members[0].size()),
                  (entropy_bits(input) + 1.0) / 8 * double(input.size()) + 400)
            << input.size() << " bytes";
    }
}

TEST(GzipMembers, EachMemberStandsAloneAndTheirConcatenationIsTheInput) {
    const auto input = noisy_bytes(10000);
    const GzipOptions options{.level = 6, .member_bytes = 4096, .threads = 3};
    const auto members = gzip_members(input, "test", options);
    ASSERT_EQ(members.size(), 3u);  // 4096 + 4096 + 1808
    const auto file = joined(members);
    const auto inflated = inflate_members(file);
    ASSERT_EQ(inflated.size(), 3u);
    EXPECT_EQ(inflated[0], std::vector<std::uint8_t>(input.begin(), input.begin() + 4096));
    EXPECT_EQ(inflated[2], std::vector<std::uint8_t>(input.begin() + 8192, input.end()));
    EXPECT_EQ(gunzip(file, "test", 1 << 20), input);  // the project's own reader
}

TEST(GzipMembers, ALabelMapGetsMatchesNotLiteralsOnly) {
    // Background, then a run of material: literals alone cannot go below a bit a byte (512 KiB
    // here); matches take a few KiB.
    std::vector<std::uint8_t> labels(4 << 20, 0);
    std::fill(labels.begin() + (1 << 20), labels.begin() + (3 << 20), 1);
    const auto file = joined(gzip_members(labels, "labels.nii.gz"));
    EXPECT_LT(file.size(), 64u * 1024);
    EXPECT_EQ(gunzip(file, "labels.nii.gz", 8 << 20), labels);
}

TEST(GzipMembers, EmptyInputIsOneEmptyMember) {
    const auto members = gzip_members({}, "empty");
    ASSERT_EQ(members.size(), 1u);
    EXPECT_TRUE(gunzip(members[0], "empty", 1024).empty());
}

TEST(GzipMembers, MembersAndProgressComeInOrderOnTheCallingThread) {
    const auto input = noisy_bytes(50000);
    std::vector<std::uint8_t> file;
    std::vector<double> seen;
    const auto caller = std::this_thread::get_id();
    bool other_thread = false;
    gzip_members(
        input, "test", {.member_bytes = 1000, .threads = 2},
        [&](std::span<const std::uint8_t> member) {
            file.insert(file.end(), member.begin(), member.end());
            other_thread |= std::this_thread::get_id() != caller;
        },
        [&](double f) {
            seen.push_back(f);
            other_thread |= std::this_thread::get_id() != caller;
        });
    EXPECT_EQ(inflate_members(file).size(), 50u);
    EXPECT_EQ(gunzip(file, "test", 1 << 20), input);
    ASSERT_FALSE(seen.empty());
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    EXPECT_EQ(seen.back(), 1.0);
    EXPECT_FALSE(other_thread);
}

TEST(GzipMembers, AFailingSinkStopsTheCompression) {
    int handed = 0;
    const auto failing = [&](std::span<const std::uint8_t>) {
        if (++handed == 3) throw VolumeError("out.nii.gz", "write failed: disk full");
    };
    EXPECT_THROW(gzip_members(noisy_bytes(100000), "out.nii.gz",
                              {.member_bytes = 1000, .threads = 2}, failing),
                 VolumeError);
    EXPECT_EQ(handed, 3);
}

TEST(AtomicFileWriter, NothingUnderTheNameUntilCommitted) {
    const auto dir = scratch_dir();
    const auto path = dir / "out.nii.gz";
    {
        AtomicFileWriter file(path.string());
        file.write(noisy_bytes(100));
    }  // an exception's way out: no commit
    EXPECT_TRUE(std::filesystem::is_empty(dir));
    AtomicFileWriter file(path.string());
    file.write(noisy_bytes(100));
    EXPECT_FALSE(std::filesystem::exists(path));
    file.commit();
    EXPECT_EQ(read_raw(path), noisy_bytes(100));
}

TEST(GzipMembers, BadSettingsNameTheFile) {
    try {
        gzip_members(noisy_bytes(10), "out/p.nii.gz", {.level = 13});
        FAIL() << "level 13 accepted";
    } catch (const VolumeError& e) {
        EXPECT_NE(std::string(e.what()).find("out/p.nii.gz"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("1..12"), std::string::npos) << e.what();
    }
    EXPECT_THROW(gzip_members(noisy_bytes(10), "x", {.member_bytes = 0}), VolumeError);
}

// Larger than one 4 MiB member, with values a probability export holds (0, 1, everything in
// between, the smallest normal float), so the bits must survive, not only the values.
Volume probability_like_volume() {
    Volume v({128, 96, 100}, 1, {0.9f, 1.1f, 1.5f});
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> p(0.0f, 1.0f);
    for (std::size_t i = 0; i < v.floats().size(); ++i)
        v.floats()[i] = i % 5 == 0 ? 0.0f : i % 11 == 0 ? 1.0f : p(rng);
    v.floats()[3] = std::numeric_limits<float>::min();
    v.orientation.sform_code = 1;
    v.orientation.srow = {{{0.9f, 0, 0, -57}, {0, 1.1f, 0, -52}, {0, 0, 1.5f, -74}}};
    return v;
}

TEST(NiftiExport, MultiMemberGzipReadsBackBitwiseEqual) {
    const auto dir = scratch_dir();
    const Volume original = probability_like_volume();
    const std::string gz = (dir / "p.nii.gz").string(), plain = (dir / "p.nii").string();
    write_nifti(gz, original);
    write_nifti(plain, original);

    const auto compressed = read_raw(gz);
    const auto members = inflate_members(compressed);
    EXPECT_GE(members.size(), 3u);                // the header, then at least two voxel members
    EXPECT_EQ(joined(members), read_raw(plain));  // gzip's rules: the members' bytes in order

    for (const std::string& path : {gz, plain}) {
        const Volume back = load_volume(path);
        ASSERT_EQ(back.dims(), original.dims()) << path;
        EXPECT_EQ(std::memcmp(test::values_of(back).data(), test::values_of(original).data(),
                              test::values_of(original).size() * sizeof(float)),
                  0)
            << path;
        EXPECT_EQ(back.orientation.srow, original.orientation.srow) << path;
    }
}

TEST(NiftiExport, ProgressRisesAndEndsAtOneAfterTheFileIsWritten) {
    const auto dir = scratch_dir();
    for (const std::string name : {"p.nii.gz", "p.nii"}) {
        const std::string path = (dir / name).string();
        std::vector<double> seen;
        NiftiWriteOptions options;
        options.progress = [&](double f) {
            seen.push_back(f);
            if (f == 1.0) {
                EXPECT_TRUE(std::filesystem::exists(path));
            }
        };
        write_nifti(path, probability_like_volume(), options);  // 4.9 MB: two pieces, or more
        ASSERT_GE(seen.size(), 3u) << name;
        EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end())) << name;
        EXPECT_EQ(seen.back(), 1.0) << name;
        EXPECT_EQ(std::count(seen.begin(), seen.end(), 1.0), 1) << name;
    }
}

}  // namespace
}  // namespace volpaint
