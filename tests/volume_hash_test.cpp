#include "common/volume/volume_hash.h"

#include <string>

#include <gtest/gtest.h>

namespace volpaint {

namespace {
std::span<const std::uint8_t> bytes_of(const std::string& s) {
    return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}
}  // namespace

TEST(VolumeHash, Xxh64MatchesTheReferenceVectors) {
    // Reference values from the xxHash library (XXH64, seed 0).
    EXPECT_EQ(xxh64(bytes_of("")), 0xEF46DB3751D8E999ULL);
    EXPECT_EQ(xxh64(bytes_of("a")), 0xD24EC4F1A98C6E5BULL);
    EXPECT_EQ(xxh64(bytes_of("abc")), 0x44BC2CF5AD770999ULL);
}

TEST(VolumeHash, StreamingEqualsOneShotForEverySplit) {
    std::string text;
    for (int i = 0; i < 200; ++i) text += char('a' + i % 26);
    const auto whole = xxh64(bytes_of(text));
    for (std::size_t step : {1u, 3u, 7u, 31u, 32u, 33u, 100u}) {
        Xxh64 h;
        for (std::size_t at = 0; at < text.size(); at += step)
            h.update(bytes_of(text.substr(at, step)));
        EXPECT_EQ(h.digest(), whole) << "step " << step;
    }
}

TEST(VolumeHash, ChangesWithVoxelsDimsChannelsAndSpacing) {
    Volume a(Dims{4, 3, 2}, 1, Spacing{1, 1, 2});
    for (std::size_t i = 0; i < a.floats().size(); ++i) a.floats()[i] = float(i);
    const auto base = volume_hash(a);
    EXPECT_EQ(volume_hash(a), base);

    Volume voxel = a;
    voxel.floats()[5] += 1e-6f;
    EXPECT_NE(volume_hash(voxel), base);
    Volume spacing = a;
    spacing.set_spacing({1, 1, 2.5f});
    EXPECT_NE(volume_hash(spacing), base);
    Volume dims(Dims{3, 4, 2}, 1, Spacing{1, 1, 2});
    std::copy(a.floats().begin(), a.floats().end(), dims.floats().begin());
    EXPECT_NE(volume_hash(dims), base);
    Volume channels(Dims{4, 1, 2}, 3, Spacing{1, 1, 2});
    std::copy(a.floats().begin(), a.floats().end(), channels.floats().begin());
    EXPECT_NE(volume_hash(channels), base);
}

TEST(VolumeHash, TextFormRoundTripsAndRejectsJunk) {
    EXPECT_EQ(format_volume_hash(0x0123456789abcdefULL), "xxh64:0123456789abcdef");
    EXPECT_EQ(parse_volume_hash("xxh64:0123456789abcdef"), 0x0123456789abcdefULL);
    EXPECT_THROW(parse_volume_hash("xxh64:0123"), std::invalid_argument);
    EXPECT_THROW(parse_volume_hash("md5:0123456789abcdef"), std::invalid_argument);
    EXPECT_THROW(parse_volume_hash("xxh64:0123456789abcdeg"), std::invalid_argument);
}

}  // namespace volpaint
